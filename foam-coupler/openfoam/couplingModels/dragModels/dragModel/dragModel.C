/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "dragModel.H"

namespace Foam
{
namespace idem
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}
}


Foam::idem::dragModel::dragModel(const word& type, const dictionary& dict)
:
    coeffs_(dict.optionalSubDict(type + "Coeffs"))
{}


Foam::autoPtr<Foam::idem::dragModel> Foam::idem::dragModel::New
(
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("type"));

    Info<< "    drag law " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "dragModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<dragModel>(cstrIter()(dict));
}
