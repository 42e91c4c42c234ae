/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::couplingReport

Description
    What the iDEM coupling model tells about each step: one line of
    postProcessing/iDEM/coupling.csv (volume and momentum balances, what the
    tests check) and the one-line summary in the log, and the warnings of a
    step (particles outside the mesh, explicit drag past its stability limit,
    over-full cells), each given a bounded number of times.

    iDEMCoeffs keyword read here: log (docs/couplingProperties.md).

SourceFiles
    couplingReport.C

\*---------------------------------------------------------------------------*/

#ifndef idem_couplingReport_H
#define idem_couplingReport_H

#include <cstdint>

#include "fvMesh.H"
#include "OFstream.H"
#include "voidFractionModel.H"

namespace Foam
{
namespace idem
{

class couplingReport
{
    autoPtr<OFstream> log_;
    label outsideWarnings_;
    label explicitWarnings_;
    //- Over-full / clamped cell counts last reported, and how many reports so far
    label spreadReported_;
    label clampedReported_;
    label placementWarnings_;

public:

    //- The balances of one step, summed over the processors
    struct balances
    {
        scalar time;
        std::int64_t demStep;
        label particles;
        label outside;
        scalar particleVolume;
        scalar solidVolume;
        scalar lostVolume;
        scalar minVoidfraction;
        vector drag;
        vector fluidSource;
        vector force;
    };

    couplingReport(const dictionary& coeffs, const fvMesh& mesh);

    //- Particles outside every processor's cells get no force (at most 5 times)
    void warnOutside(label outside, const word& timeName);

    //- Explicit drag relaxes the fluid velocity by the factor 1 - dt Ksl/(rho n) per
    //  step; past 2 it grows without bound (at most 3 times)
    void checkExplicitDrag
    (
        scalar rMax,
        scalar minimum,
        const word& timeName
    );

    //- Over-full cells, told when it starts and whenever the counts change (at most
    //  10 times; the unplaced volume of every step is in column lostVolume)
    void warnPlacement
    (
        label spread,
        label clamped,
        label cells,
        scalar lost,
        const voidFractionModel& model,
        const word& timeName
    );

    //- The one-line summary of the step in the log
    void summarise(const balances& b) const;

    //- The step's line of coupling.csv
    void record(const balances& b);
};

} // End namespace idem
} // End namespace Foam

#endif
