/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::dragModels::HuilinGidaspow

Description
    Huilin and Gidaspow (2003), eqs. 18-19 of the seed paper: a smooth blend
    of Ergun (dense) and Wen-Yu (dilute),

        C_D = psi C_D,Ergun + (1 - psi) C_D,WenYu                    (eq. 18)
        psi = 1/2 + arctan(150 x 1.75 (0.8 - n))/pi                 (eq. 19)

    with n the fluid volume fraction alpha_f.
    Returned as C_D Re (see dragModel.H), Re = rho_f d |u_f - v_p|/mu_f with
    the interstitial slip velocity and the equivalent diameter d.

Usage
    \verbatim
        dragModel { type HuilinGidaspow; }
    \endverbatim
    No coefficients.

SourceFiles
    HuilinGidaspow.C

\*---------------------------------------------------------------------------*/

#ifndef idem_dragModels_HuilinGidaspow_H
#define idem_dragModels_HuilinGidaspow_H

#include "dragModel.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{

class HuilinGidaspow
:
    public dragModel
{
public:

    TypeName("HuilinGidaspow");

    explicit HuilinGidaspow(const dictionary& dict) : dragModel(typeName, dict) {}

    virtual ~HuilinGidaspow() = default;

    //- C_D Re: ::idem::fluid::huilinGidaspowCdRe (liggghts-plugins/core, idem/fluid/drag.h)
    virtual scalar CdRe(const scalar Re, const scalar n) const;
};

} // End namespace dragModels
} // End namespace idem
} // End namespace Foam

#endif
