/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::couplingModel

Description
    Base class of the CFD side of the CFD-iDEM coupling (seed paper, sect. 2.3-2.4):
    the object that, once per fluid time step, brings the particle phase into idemFoam's
    exchange fields and sends the fluid forces back.

    Selected at run time by the 'type' entry of constant/couplingProperties; coefficients
    come from the optional '<type>Coeffs' sub-dictionary. Without a couplingProperties file
    the 'none' model is used and idemFoam is pisoFoam with a void-fraction field.

    Where the exchange fields enter idemFoam (docs/idemFoam.md, eqs. 1-2):
    \verbatim
        ddt(n U) + div(phi U) - div(n nuEff dev2-stress)
            = - n grad(p) + Ksl (Us - U)/rho + fExplicit/rho          (eq. 2)
        ddt(n) + div(phi) = 0                                       (eq. 1)
    \endverbatim
    with phi the superficial (n-weighted) face flux.

    Hooks, in the order idemFoam calls them in each time step:
      - beforeFluidStep(): after the time increment, before the momentum predictor.
        Fill voidfraction (n), Ksl, Us, fExplicit for the new time level.
      - afterFluidStep(): after the PISO correctors and the turbulence correction, before
        the fields are written. Compute the fluid-to-particle forces (eqs. 16-20) from
        U, p, n and send them to the DEM side.

Usage
    constant/couplingProperties:
    \verbatim
        type        none;          // or prescribed, ... (a miss lists the valid types)
        <type>Coeffs { ... }       // optional, model specific
    \endverbatim

    How to add a model:
      1. copy couplingModels/none to couplingModels/<name>, rename the class;
      2. keep TypeName("<name>") and the addToRunTimeSelectionTable line in the .C;
      3. re-run cmake (the sources are globbed into libidemCouplingModels).

SourceFiles
    couplingModel.C
    couplingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef idem_couplingModel_H
#define idem_couplingModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "dimensionedScalar.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace idem
{

/*---------------------------------------------------------------------------*\
                        Struct couplingFields
\*---------------------------------------------------------------------------*/

//- The fields idemFoam shares with the coupling (owned by the solver, createFields.H).
struct couplingFields
{
    const fvMesh& mesh;

    // Written by the coupling (beforeFluidStep)

        //- Void fraction (porosity) n [-]; eqs. 1-2
        volScalarField& voidfraction;
        //- Implicit exchange coefficient Ksl [kg/m^3/s]: the particles exert
        //  Ksl (Us - U) per unit cell volume on the fluid
        volScalarField& Ksl;
        //- Cell-averaged particle velocity Us [m/s] paired with Ksl
        volVectorField& Us;
        //- Explicit force density of the particles on the fluid [N/m^3]
        volVectorField& fExplicit;

    // Read by the coupling (afterFluidStep)

        //- Interstitial fluid velocity u_f [m/s]
        const volVectorField& U;
        //- Kinematic pressure p/rho_f [m^2/s^2] (hydrostatic part excluded)
        const volScalarField& p;
        //- Superficial volumetric face flux (n u_f)_f . S_f [m^3/s]
        const surfaceScalarField& phi;
        //- Fluid density rho_f [kg/m^3] (transportProperties 'rho')
        const dimensionedScalar& rho;
};


/*---------------------------------------------------------------------------*\
                        Class couplingModel Declaration
\*---------------------------------------------------------------------------*/

class couplingModel
{
protected:

    //- The whole couplingProperties dictionary
    const dictionary& dict_;

    //- The '<type>Coeffs' sub-dictionary (empty if absent)
    const dictionary coeffs_;

    //- The solver's fields
    couplingFields& fields_;


public:

    //- Runtime type information
    TypeName("couplingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        couplingModel,
        dictionary,
        (const dictionary& dict, couplingFields& fields),
        (dict, fields)
    );


    // Constructors

        couplingModel
        (
            const word& type,
            const dictionary& dict,
            couplingFields& fields
        );

        //- No copy
        couplingModel(const couplingModel&) = delete;
        void operator=(const couplingModel&) = delete;


    //- Select the model named by the 'type' entry of dict; on a miss,
    //  stop with the list of valid types
    static autoPtr<couplingModel> New
    (
        const dictionary& dict,
        couplingFields& fields
    );


    virtual ~couplingModel() = default;


    // Member Functions

        //- May Ksl, Us or fExplicit be non-zero? If false (and no such field
        //  was read from the case), idemFoam leaves those terms out of eq. 2.
        virtual bool exchangesMomentum() const = 0;

        //- Hook 1: set voidfraction, Ksl, Us, fExplicit for the new time level
        virtual void beforeFluidStep() = 0;

        //- Hook 2: fluid-to-particle forces from the new U, p, voidfraction
        virtual void afterFluidStep() = 0;

        //- State beyond the fields that the next step needs, into the time directory of a
        //  checkpoint (checkpointWriter; read back by the model from its start time)
        virtual void writeState(const fileName& timeDir) const {}
};


} // End namespace idem
} // End namespace Foam

#endif
