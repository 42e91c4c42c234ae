/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "HuilinGidaspow.H"
#include "addToRunTimeSelectionTable.H"
#include "Ergun.H"
#include "WenYu.H"
#include "mathematicalConstants.H"
namespace Foam
{
namespace idem
{
namespace dragModels
{
    defineTypeNameAndDebug(HuilinGidaspow, 0);
    addToRunTimeSelectionTable(dragModel, HuilinGidaspow, dictionary);
}
}
}


Foam::scalar Foam::idem::dragModels::HuilinGidaspow::law(const scalar Re, const scalar n)
{
    // eq. 19: psi = 0.5 + arctan(262.5 (0.8 - alpha_f))/pi
    const scalar psi = 0.5 + Foam::atan(150.0*1.75*(0.8 - n))/constant::mathematical::pi;
    // eq. 18
    return psi*Ergun::law(Re, n) + (1 - psi)*WenYu::law(Re, n);
}
