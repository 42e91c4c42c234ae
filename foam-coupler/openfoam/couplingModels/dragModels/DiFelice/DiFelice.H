/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::dragModels::DiFelice

Description
    Di Felice (1994): the single-sphere C_D0 = (0.63 + 4.8/sqrt(Re_s))^2 of
    Dallavalle at the superficial Reynolds number Re_s = n Re, times the voidage
    function n^-chi, chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)^2/2), on the
    superficial slip velocity n (u - v). Per particle, in the C_D form of eq. 17:

        C_D = C_D0(n Re) n^(2 - chi)
    Returned as C_D Re (see dragModel.H), Re = rho_f d |u_f - v_p|/mu_f with
    the interstitial slip velocity and the equivalent diameter d.

Usage
    \verbatim
        dragModel { type DiFelice; }
    \endverbatim
    No coefficients.

SourceFiles
    DiFelice.C

\*---------------------------------------------------------------------------*/

#ifndef idem_dragModels_DiFelice_H
#define idem_dragModels_DiFelice_H

#include "dragModel.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{

class DiFelice
:
    public dragModel
{
public:

    TypeName("DiFelice");

    explicit DiFelice(const dictionary& dict) : dragModel(typeName, dict) {}

    virtual ~DiFelice() = default;

    //- C_D Re: ::idem::fluid::diFeliceCdRe (liggghts-plugins/core, idem/fluid/drag.h)
    virtual scalar CdRe(const scalar Re, const scalar n) const;
};

} // End namespace dragModels
} // End namespace idem
} // End namespace Foam

#endif
