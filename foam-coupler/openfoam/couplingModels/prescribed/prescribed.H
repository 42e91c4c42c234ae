/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::couplingModels::prescribed

Description
    A particle phase given by the case instead of a DEM process: a void-fraction
    field that moves between two given fields with a function of time,

        n(x, t) = (1 - w(t)) nFrom(x) + w(t) nTo(x),

    set at the start of every time step (hook 1). Ksl, Us and fExplicit keep what
    the case gave in 0/ (they enter eq. 2 through the solver). No force is sent
    anywhere (hook 2 does nothing). Use: fixed beds of known porosity, tests of
    the mass balance with a time-varying n (eq. 1), and debugging coupled cases
    without a DEM process.

Usage
    constant/couplingProperties:
    \verbatim
        type    prescribed;
        prescribedCoeffs
        {
            from    voidfractionFrom;
            to      voidfractionTo;
            weight  table ((0 0) (1 1));
        }
    \endverbatim

    \table
        Property | Description                           | Type      | Required | Default
        from     | field nFrom, read from the start time | word      | no  | voidfractionFrom
        to       | field nTo, read from the start time   | word      | no  | voidfractionTo
        weight   | w(t), any OpenFOAM Function1 of time  | Function1 | yes |
    \endtable

    Both fields must have values in (0, 1]; w(t) outside [0, 1] extrapolates.

SourceFiles
    prescribed.C

\*---------------------------------------------------------------------------*/

#ifndef idem_couplingModels_prescribed_H
#define idem_couplingModels_prescribed_H

#include "couplingModel.H"
#include "Function1.H"

namespace Foam
{
namespace idem
{
namespace couplingModels
{

class prescribed
:
    public couplingModel
{
    // Private data

        //- n at w = 0
        volScalarField nFrom_;

        //- n at w = 1
        volScalarField nTo_;

        //- w(t)
        autoPtr<Function1<scalar>> weight_;


    // Private Member Functions

        //- n = (1 - w) nFrom + w nTo at the current time
        void setVoidfraction();


public:

    TypeName("prescribed");

    prescribed(const dictionary& dict, couplingFields& fields);

    virtual ~prescribed() = default;

    //- Ksl, Us, fExplicit are whatever 0/ gave: they may be non-zero
    virtual bool exchangesMomentum() const { return true; }

    virtual void beforeFluidStep();

    virtual void afterFluidStep() {}
};

} // End namespace couplingModels
} // End namespace idem
} // End namespace Foam

#endif
