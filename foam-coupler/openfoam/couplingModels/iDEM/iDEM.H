/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::couplingModels::iDEM

Description
    Two-way coupling with a running LIGGGHTS process (fix couple/foam) through
    the exchange (foam-coupler/exchange, the transport chosen by 'transport').
    Once per fluid time step (hook 1, before the momentum predictor) it

      1. waits for the DEM side's particles of this step (bounded wait: a dead
         or stalled DEM process stops the run with a message naming it);
      2. reads them in place and keeps those whose centre lies in this
         processor's cells;
      3. sets the void fraction n (eqs. 1-2) with the voidFractionModel;
      4. computes per particle, from the fluid state at the start of the step,
         the drag of eq. 17 with the dragModel (C_D of eqs. 18-19 for
         HuilinGidaspow) on the projected area A' or the equivalent sphere,
         the pressure-gradient force -V_p grad p of eq. 20 (eq. 16: F = F_D +
         F_grad p) and the optional buoyancy and viscous-stress terms;
      5. puts minus the drag into the fluid (exactly: the same cell shares as
         the void fraction), explicitly in fExplicit or semi-implicitly in
         Ksl, Us (implicit yes), and writes each particle's force (and for
         implicit coupling K and the fluid velocity) back to the segment.

    beforeFluidStep is these steps by name: exchangeLink::awaitDem,
    placeParticles (1-3), fluidStateAtParticles, particleForces (4, and the
    write-back), reactionOnFluid (5), report. The formulas are the core's
    (liggghts-plugins/core: idem/fluid/drag.h, idem/shape/projected_area.h);
    this class only gathers the fluid state and distributes the reaction.

    The fluid equation carries - n grad p (idemFoam, eq. 2), i.e. the pressure
    field already acts on the fluid fraction only: the pressure-gradient,
    buoyancy and viscous forces on the particles are the fluid's stress acting
    on the solid and are therefore NOT fed back (Zhou et al. 2010, "model A");
    what is fed back is the drag, and sum over cells of the fluid source equals
    minus the sum of the particles' drag to round-off (logged every step).

    Forces on the particles, as written to the segment:
        explicit:  fluidForce = F_D + F_other
        implicit:  fluidForce = F_other, exchangeCoefficient K, fluidVelocity u_f;
                   the DEM side applies K (u_f - v_p) + F_other every DEM step.

Usage
    constant/couplingProperties:
    \verbatim
        type        iDEM;
        iDEMCoeffs
        {
            transport       shm;               // the only one so far
            segment         "/idem.mycase.1a2b3c4d";  // default: from the case path
            implicit        no;
            voidFractionModel { type divided; minimum 0.1; }
            dragModel       { type HuilinGidaspow; }
            area            projected;         // projected | sphere
            shapes          "../dem/shapes.idem";
            pressureGradientForce yes;
            buoyancy        no;
            g               (0 0 -9.81);
            viscousForce    no;
            stallTimeout    10;
            attachTimeout   60;
        }
    \endverbatim

    \table
        Property | Description                                  | Type | Required | Default
        transport | exchange transport (shm: shared memory, one machine) | word | no | shm
        segment  | exchange address (shm: POSIX name, leading /)  | string | no | derived from the case path
        implicit | semi-implicit drag (Ksl, Us) instead of fExplicit | bool | no | no
        voidFractionModel | sub-dictionary with 'type' (centre, divided) | dict | yes |
        dragModel | sub-dictionary with 'type' (Ergun, WenYu, DiFelice, HuilinGidaspow) | dict | yes |
        area     | drag area: projected (A', eq. 17) or sphere  | word | no | projected
        shapes   | shape-template file written by fix couple/foam, for area projected | fileName | no | shapes.idem
        pressureGradientForce | -V_p grad p on the particles (eq. 20) | bool | no | yes
        buoyancy | -rho_f V_p g on the particles (p excludes the hydrostatic part) | bool | no | no
        g        | gravity, needed for buoyancy                 | vector | if buoyancy |
        viscousForce | V_p div(tau) = rho_f V_p nu lap(U) on the particles | bool | no | no
        stallTimeout | seconds without a DEM heartbeat before the run stops | scalar | no | 10
        attachTimeout | seconds to wait for the DEM side to create the segment | scalar | no | 60
        log      | write postProcessing/iDEM/coupling.csv        | bool | no | yes
    \endtable

    Reference page: docs/couplingProperties.md.

SourceFiles
    iDEM.C, and the helpers exchangeLink, particlePlacement, particleShapes,
    couplingReport (one file pair each, this folder)

\*---------------------------------------------------------------------------*/

#ifndef idem_couplingModels_iDEM_H
#define idem_couplingModels_iDEM_H

// The exchange and the core first: plain C++17, no OpenFOAM macro may touch them
#include "exchangeLink.H"
#include "particleShapes.H"
#include "particlePlacement.H"
#include "couplingReport.H"

#include "couplingModel.H"
#include "voidFractionModel.H"
#include "dragModel.H"
#include "cellLocator.H"

namespace Foam
{
namespace idem
{
namespace couplingModels
{

class iDEM
:
    public couplingModel
{
public:

    //- Which forces act and how the drag is coupled (iDEMCoeffs)
    struct forceTerms
    {
        bool implicit;
        bool projectedArea;
        bool pressureGradient;
        bool buoyancy;
        vector g;
        bool viscous;
        //- Laminar kinematic viscosity nu_f [m^2/s] (transportProperties)
        scalar nu;
    };

    //- The fluid at a particle: cell values weighted by its void-fraction shares
    struct fluidAtParticle
    {
        vector velocity;
        scalar voidfraction;
        vector pressureGradient;   // of the kinematic pressure
        vector velocityLaplacian;
    };

    //- A particle's force (eqs. 16-20) and what its reaction needs
    struct particleForce
    {
        vector velocity;           // v_p
        scalar K;                  // exchange coefficient of eq. 17
        vector drag;               // F_D = K (u_f - v_p)
        vector other;              // pressure gradient and the optional terms
    };

    //- The sums of a step over this processor's particles
    struct forceSums
    {
        vector drag;
        vector force;
        label outside;             // particles outside every processor's cells
    };

private:

    // Settings and models

        forceTerms terms_;
        autoPtr<voidFractionModel> voidFraction_;
        autoPtr<dragModel> drag_;

    // Parts

        exchangeLink link_;
        particleShapes shapes_;
        cellLocator cells_;
        particlePlacement placement_;
        couplingReport report_;

    // This step, per particle of placement_.tags()

        DynamicList<fluidAtParticle> fluid_;
        DynamicList<particleForce> forces_;
        //- Explicit drag: the exchange coefficient per cell, sum w K / V_c
        scalarField betaExplicit_;


    // Private Member Functions

        //- The fields the models read and write
        ::idem::exchange::FieldSet requiredFields() const;

        //- Why the DEM side's offer does not suit the models ("" if it does)
        std::string offerProblem(const ::idem::exchange::FieldSet& offered) const;

        void zeroExchangeFields();

        //- The DEM side finished: the fluid run ends
        void endRun();

        //- The cell hints of a checkpoint, if the start time has them (writeState)
        void readState();

        // The steps of beforeFluidStep, in order

            //- Cells and shares of this processor's particles, the void fraction
            //  (eqs. 1-2); returns how many lie outside this processor's cells
            label placeParticles
            (
                const ::idem::exchange::StepStamp& dem,
                voidFractionModel::placement& placed
            );

            //- u_f, n, grad p (and lap U) at each particle
            void fluidStateAtParticles();

            //- F_D (eq. 17) and F_grad p (eq. 20) of each particle, written to
            //  the exchange; returns the sums
            forceSums particleForces(label outsideHere);

            //- Minus the drag into the fluid, with the void-fraction shares:
            //  Ksl and Us (implicit) or fExplicit
            void reactionOnFluid();

            //- Balances, warnings, the log line
            void report
            (
                const ::idem::exchange::StepStamp& dem,
                const voidFractionModel::placement& placed,
                const forceSums& sums
            );

        //- The drag area of a particle: A' normal to the slip or the sphere's
        scalar dragArea
        (
            label tag,
            const vector& slip,
            scalar magSlip,
            scalar d,
            const ::idem::exchange::ParticleArray<::idem::exchange::Quat>& orientation,
            const ::idem::exchange::ParticleArray<std::int32_t>& shapeId
        );

        //- The shapes file, the first time a polyhedron is coupled
        void readShapesIfNeeded();

        //- The arrays of the CFD side's answer per particle: the fluid force and,
        //  for implicit coupling, the exchange coefficient and the fluid velocity
        //  (empty views otherwise)
        struct answerArrays
        {
            ::idem::exchange::ParticleArray<::idem::exchange::Vec3> force;
            ::idem::exchange::ParticleArray<double> coefficient;
            ::idem::exchange::ParticleArray<::idem::exchange::Vec3> fluidVelocity;
        };
        answerArrays answerArraysOf(::idem::exchange::ExchangeChannel& channel) const;

        //- Zero force for the particles outside every processor's cells; returns
        //  their number
        label zeroParticlesOutside(label outsideHere);

public:

    TypeName("iDEM");

    iDEM(const dictionary& dict, couplingFields& fields);

    virtual ~iDEM() = default;

    virtual bool exchangesMomentum() const { return true; }

    virtual void beforeFluidStep();

    virtual void afterFluidStep() {}

    //- The placement's cell hints (uniform/iDEMcellHints), read back at the start time
    virtual void writeState(const fileName& timeDir) const;
};

} // End namespace couplingModels
} // End namespace idem
} // End namespace Foam

#endif
