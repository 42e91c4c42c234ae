/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::dragModels::WenYu

Description
    Wen and Yu (1966) as used by Gidaspow (1994) for dilute suspensions:
    beta = 3/4 C_D0 n (1-n) rho |u-v| n^-2.65/d with the single-sphere
    C_D0 = 24/(n Re) (1 + 0.15 (n Re)^0.687) for n Re < 1000, 0.44 above.
    Per particle, in the C_D form of eq. 17:

        C_D = C_D0(n Re) n^-1.65

    At n = 1 it is the Schiller-Naumann correlation.
    Returned as C_D Re (see dragModel.H), Re = rho_f d |u_f - v_p|/mu_f with
    the interstitial slip velocity and the equivalent diameter d.

Usage
    \verbatim
        dragModel { type WenYu; }
    \endverbatim
    No coefficients.

SourceFiles
    WenYu.C

\*---------------------------------------------------------------------------*/

#ifndef idem_dragModels_WenYu_H
#define idem_dragModels_WenYu_H

#include "dragModel.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{

class WenYu
:
    public dragModel
{
public:

    TypeName("WenYu");

    explicit WenYu(const dictionary& dict) : dragModel(typeName, dict) {}

    virtual ~WenYu() = default;

    //- C_D Re: ::idem::fluid::wenYuCdRe (liggghts-plugins/core, idem/fluid/drag.h)
    virtual scalar CdRe(const scalar Re, const scalar n) const;
};

} // End namespace dragModels
} // End namespace idem
} // End namespace Foam

#endif
