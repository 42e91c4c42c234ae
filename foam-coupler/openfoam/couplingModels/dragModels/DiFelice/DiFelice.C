/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "DiFelice.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{
    defineTypeNameAndDebug(DiFelice, 0);
    addToRunTimeSelectionTable(dragModel, DiFelice, dictionary);
}
}
}


Foam::scalar Foam::idem::dragModels::DiFelice::law(const scalar Re, const scalar n)
{
    // C_D Re = (0.63 sqrt(Re_s) + 4.8)^2 / n  n^(2 - chi),  Re_s = n Re  (Di Felice 1994)
    const scalar Res = n*Re;
    const scalar root = Foam::sqrt(Res);
    const scalar Cd0Res = Foam::sqr(0.63*root + 4.8);       // C_D0 Re_s, finite at 0
    const scalar lg = Foam::log10(Foam::max(Res, SMALL));
    const scalar chi = 3.7 - 0.65*Foam::exp(-0.5*Foam::sqr(1.5 - lg));
    return Cd0Res/n*Foam::pow(n, 2 - chi);
}
