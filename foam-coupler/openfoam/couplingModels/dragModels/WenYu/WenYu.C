/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "WenYu.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace dragModels
{
    defineTypeNameAndDebug(WenYu, 0);
    addToRunTimeSelectionTable(dragModel, WenYu, dictionary);
}
}
}


Foam::scalar Foam::idem::dragModels::WenYu::law(const scalar Re, const scalar n)
{
    // C_D Re = C_D0(n Re) n^-1.65 Re, C_D0 of Schiller-Naumann (Wen & Yu 1966)
    const scalar nRe = n*Re;
    const scalar Cd0Re =
        nRe < 1000
      ? 24.0/n*(1 + 0.15*Foam::pow(nRe, 0.687))
      : 0.44*Re;
    return Cd0Re*Foam::pow(n, -1.65);
}
