/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::couplingModels::iDEM

Description
    Two-way coupling with a running LIGGGHTS process (fix couple/foam) through
    the shared-memory exchange (foam-coupler/exchange). Once per fluid time step
    (hook 1, before the momentum predictor) it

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
        segment  | exchange segment name (POSIX shm, leading /)  | string | no | segmentNameFor(case)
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
    iDEM.C

\*---------------------------------------------------------------------------*/

#ifndef idem_couplingModels_iDEM_H
#define idem_couplingModels_iDEM_H

#include <memory>
#include <string>
#include <vector>

#include "idem/exchange/fields.h"

#include "couplingModel.H"
#include "voidFractionModel.H"
#include "dragModel.H"
#include "cellLocator.H"
#include "OFstream.H"

namespace idem { namespace exchange { class SharedMemoryChannel; } }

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
    // Settings

        word segment_;
        bool implicit_;
        bool projectedArea_;
        bool pressureGradient_;
        bool buoyancy_;
        vector g_;
        bool viscous_;
        scalar stallTimeout_;
        scalar attachTimeout_;

    // Models

        autoPtr<voidFractionModel> voidFraction_;
        autoPtr<dragModel> drag_;

        //- Laminar kinematic viscosity nu_f [m^2/s] (transportProperties)
        scalar nu_;

        //- Face area vectors of each shape template (unit equivalent diameter)
        std::vector<std::vector<vector>> shapeFaces_;
        fileName shapesFile_;

    // State

        cellLocator cells_;
        std::unique_ptr<::idem::exchange::SharedMemoryChannel> channel_;
        std::vector<label> cellHint_;
        bool finished_;
        label exchanges_;
        scalar lastDemTime_;
        label outsideWarned_;
        //- Over-full / clamped cell counts last reported, and how many reports so far
        label spreadReported_;
        label clampedReported_;
        label placementWarnings_;
        //- Warnings of an unstable explicit drag so far
        label explicitWarnings_;
        autoPtr<OFstream> log_;

    // Per-step particle lists (this processor's particles)

        DynamicList<label> tags_;
        DynamicList<scalar> volumes_;
        DynamicList<label> first_;
        DynamicList<cellWeight> weights_;

    // A particle that has not moved since the last exchange (a frozen skeleton) keeps its
    // cell and its shares as the void-fraction model gave them (before any spreading)

        //- Per tag: the exchange that last placed it, its centre and diameter then, and
        //  where its shares lie in placedShares_
        struct lastPlacement
        {
            label exchange = -1;
            ::idem::exchange::Vec3 position{0, 0, 0};
            scalar diameter = 0;
            label start = 0;
            label count = 0;
        };
        std::vector<lastPlacement> placed_;
        DynamicList<cellWeight> placedShares_;
        DynamicList<cellWeight> nextPlacedShares_;


    // Private Member Functions

        //- The fields the models read and write
        ::idem::exchange::FieldSet requiredFields() const;
        void openChannel();
        void readShapes();
        //- Projected area of a particle normal to the unit world direction dir
        scalar projectedArea(label shape, const vector& qv, scalar qw,
                             const vector& dir, scalar d) const;
        //- Mark the exchange failed, remove the segment, stop with a message
        [[noreturn]] void abort(const std::string& why);
        void zeroExchangeFields();

public:

    TypeName("iDEM");

    iDEM(const dictionary& dict, couplingFields& fields);

    virtual ~iDEM();

    virtual bool exchangesMomentum() const { return true; }

    virtual void beforeFluidStep();

    virtual void afterFluidStep() {}
};

} // End namespace couplingModels
} // End namespace idem
} // End namespace Foam

#endif
