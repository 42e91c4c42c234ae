// resumedTime.H - OpenFOAM's Time, started at a later time of a run (idemFoam -startTime, the
// time of a checkpoint that idem-run --resume continues; docs/idemFoam.md)

#ifndef idem_resumedTime_H
#define idem_resumedTime_H

#include "Time.H"

namespace Foam
{
namespace idem
{

//- With writeControl runTime or adjustableRunTime, OpenFOAM counts write times from the start
//  time, so that a restart at 0.4 with writeInterval 0.25 writes 0.65, 0.9 instead of 0.5,
//  0.75, 1.0. Here they are counted from the run's first start, startTime - timeIndex deltaT
//  (the time index read from uniform/time), as the uninterrupted run counted them.
class resumedTime
:
    public Time
{
public:

    resumedTime(const dictionary& controlDict, const fileName& rootPath, const fileName& caseName)
    :
        Time(controlDict, rootPath, caseName)
    {
        startTime_ = value() - timeIndex()*deltaTValue();
        writeTimeIndex_ = label(((value() - startTime_) + 0.5*deltaT_)/writeInterval_);
    }
};

} // End namespace idem
} // End namespace Foam

#endif
