/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::couplingModels::none

Description
    No particles: the exchange fields keep what the case gave in 0/ (by default
    voidfraction = 1, Ksl = 0, Us = 0, fExplicit = 0). This is the default when
    constant/couplingProperties does not exist; then idemFoam reproduces pisoFoam.

Usage
    \verbatim
        type    none;
    \endverbatim
    No coefficients.

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef idem_couplingModels_none_H
#define idem_couplingModels_none_H

#include "couplingModel.H"

namespace Foam
{
namespace idem
{
namespace couplingModels
{

class none
:
    public couplingModel
{
public:

    TypeName("none");

    none(const dictionary& dict, couplingFields& fields);

    virtual ~none() = default;

    //- Nothing is exchanged (fields read from 0/ are still applied by the solver)
    virtual bool exchangesMomentum() const { return false; }

    virtual void beforeFluidStep() {}

    virtual void afterFluidStep() {}
};

} // End namespace couplingModels
} // End namespace idem
} // End namespace Foam

#endif
