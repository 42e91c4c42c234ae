/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::dragModels::Ergun

Description
    Ergun (1952) through Gidaspow's (1994) exchange coefficient of a dense
    bed, beta = 150 (1-n)^2 mu/(n d^2) + 1.75 (1-n) rho |u-v|/d, per particle
    F = beta V_p/(1-n) (u - v). In the C_D form of eq. 17 (sphere area):

        C_D = 4/3 (150 (1-n)/(n Re) + 1.75)

    so that a fixed bed of porosity n reproduces Ergun's pressure drop
    -dP/dz = 150 (1-n)^2 mu U/(n^3 d^2) + 1.75 (1-n) rho U^2/(n^3 d) for the
    superficial velocity U. Valid for dense beds (n < 0.8).
    Returned as C_D Re (see dragModel.H), Re = rho_f d |u_f - v_p|/mu_f with
    the interstitial slip velocity and the equivalent diameter d.

Usage
    \verbatim
        dragModel { type Ergun; }
    \endverbatim
    No coefficients.

SourceFiles
    Ergun.C

\*---------------------------------------------------------------------------*/

#ifndef idem_dragModels_Ergun_H
#define idem_dragModels_Ergun_H

#include "dragModel.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{

class Ergun
:
    public dragModel
{
public:

    TypeName("Ergun");

    explicit Ergun(const dictionary& dict) : dragModel(typeName, dict) {}

    virtual ~Ergun() = default;

    //- C_D Re: ::idem::fluid::ergunCdRe (liggghts-plugins/core, idem/fluid/drag.h)
    virtual scalar CdRe(const scalar Re, const scalar n) const;
};

} // End namespace dragModels
} // End namespace idem
} // End namespace Foam

#endif
