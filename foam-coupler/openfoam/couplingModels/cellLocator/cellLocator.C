/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "cellLocator.H"

Foam::idem::cellLocator::cellLocator(const polyMesh& mesh)
:
    mesh_(mesh),
    faceNormal_(mesh.nFaces()),
    faceWarp_(mesh.nFaces(), 0),
    bounds_(mesh.points(), false),
    search_(mesh)
{
    const pointField& pts = mesh.points();
    const vectorField& Sf = mesh.faceAreas();
    const vectorField& Cf = mesh.faceCentres();
    forAll(faceWarp_, facei)
    {
        const vector n = Sf[facei]/mag(Sf[facei]);
        faceNormal_[facei] = n;
        for (const label pointi : mesh.faces()[facei])
        {
            faceWarp_[facei] = max(faceWarp_[facei], mag((pts[pointi] - Cf[facei]) & n));
        }
    }
}


bool Foam::idem::cellLocator::insideCell
(
    const point& x,
    const scalar R,
    const label c
) const
{
    const vectorField& Cf = mesh_.faceCentres();
    const labelList& owner = mesh_.faceOwner();
    for (const label facei : mesh_.cells()[c])
    {
        // outward unit normal of the face seen from cell c
        const vector n = (owner[facei] == c ? 1 : -1)*faceNormal_[facei];
        if (((Cf[facei] - x) & n) <= R + faceWarp_[facei]) return false;
    }
    return true;
}


Foam::label Foam::idem::cellLocator::findCell
(
    const point& x,
    const label hint
) const
{
    if (hint >= 0 && hint < mesh_.nCells())
    {
        if (insideCell(x, 0, hint)) return hint;
        for (const label nb : mesh_.cellCells()[hint])
        {
            if (insideCell(x, 0, nb)) return nb;
        }
        if (mesh_.pointInCell(x, hint)) return hint;
    }
    // the cells lie within their points' box: outside it, none holds x (the box's own
    // test is inclusive, so a point on it still goes to the exact search)
    if (!bounds_.contains(x)) return -1;
    // the octree (seed -1): meshSearch's walk from a seed cell follows the nearest cell
    // centre and can stop at -1 beside the right cell (warped cells; the test of
    // tests/integration/idemfoam_cell_locator found it)
    return search_.findCell(x, -1, true);
}
