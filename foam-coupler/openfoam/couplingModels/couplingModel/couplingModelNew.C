/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "couplingModel.H"

Foam::autoPtr<Foam::idem::couplingModel> Foam::idem::couplingModel::New
(
    const dictionary& dict,
    couplingFields& fields
)
{
    const word modelType(dict.get<word>("type"));

    Info<< "Selecting iDEM coupling model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "couplingModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<couplingModel>(cstrIter()(dict, fields));
}
