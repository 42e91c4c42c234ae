/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::dragModel

Description
    Base class of the drag laws of the iDEM coupling model. A drag law is ONE
    function of the particle Reynolds number and the local voidage: it returns
    the product C_D Re of the effective drag coefficient (voidage corrections
    included) and

        Re = rho_f d |u_f - v_p| / mu_f          (interstitial slip velocity)

    The particle loop (couplingModels/iDEM, once for all laws) turns it into the
    drag force of eq. 17 of the seed paper,

        F_D = 1/2 A C_D rho_f |u_f - v_p| (u_f - v_p) = K (u_f - v_p),
        K   = 1/2 A mu_f (C_D Re)/d                              [kg/s]

    with A the projected area A' of the polyhedron normal to the slip velocity
    (eq. 17) or the equivalent sphere's pi d^2/4, and d the equivalent diameter.
    C_D Re stays finite at zero slip, so a particle at rest in still fluid gets
    a finite K and zero force.

Usage
    In iDEMCoeffs of constant/couplingProperties:
    \verbatim
        dragModel
        {
            type        HuilinGidaspow;  // Ergun | WenYu | DiFelice | HuilinGidaspow
            <type>Coeffs { ... }          // optional, law specific
        }
    \endverbatim

    Each law is a function of the framework-free core (idem/fluid/drag.h in
    liggghts-plugins/core, unit-tested in tests/unit/core/fluid); the models
    here only select it by name.

    How to add a law: write its C_D Re as a function in idem/fluid/drag.h and
    src/fluid/drag.cpp with a unit test; copy dragModels/WenYu to
    dragModels/<name>, rename the class, keep TypeName("<name>") and
    addToRunTimeSelectionTable, let CdRe(Re, n) call the core function; re-run
    cmake.

SourceFiles
    dragModel.C

\*---------------------------------------------------------------------------*/

#ifndef idem_dragModel_H
#define idem_dragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace idem
{

class dragModel
{
protected:

    //- The '<type>Coeffs' sub-dictionary (empty if absent)
    const dictionary coeffs_;

public:

    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        dragModel,
        dictionary,
        (const dictionary& dict),
        (dict)
    );

    dragModel(const word& type, const dictionary& dict);

    //- Select by the 'type' entry of dict; a miss lists the valid types
    static autoPtr<dragModel> New(const dictionary& dict);

    virtual ~dragModel() = default;

    //- C_D Re as a function of Re (>= 0) and the voidage n in (0, 1]
    virtual scalar CdRe(const scalar Re, const scalar n) const = 0;
};

} // End namespace idem
} // End namespace Foam

#endif
