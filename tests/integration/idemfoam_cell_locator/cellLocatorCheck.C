/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

    cellLocatorCheck: Foam::idem::cellLocator (the coupling's point location)
    against OpenFOAM's own octree search (meshSearch::findCell with the tree,
    the exact tetrahedral point-in-cell test), on this case's mesh, serial or
    -parallel (each processor its own cells). Points:
      - uniform in the global mesh box grown by 10 % (on a decomposed case most
        lie in another processor's cells or outside the mesh), with no hint, a
        random cell as hint, and the answer's own cell as hint;
      - near faces: each face centre moved along the face normal by
        +-1e-9 .. 1e-2 of the cell size (the face-plane test's warp margin);
      - walks: a point moving in steps of up to 0.3 cell sizes, each step with
        the previous answer as hint (a particle followed from exchange to
        exchange).
    Prints the counts and exits 1 if any answer differs.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "meshSearch.H"
#include "Random.H"
#include "cellLocator.H"

int main(int argc, char* argv[])
{
    argList::addOption("points", "N", "uniform points per processor (default 20000)");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createPolyMesh.H"

    label nPoints = 20000;
    args.readIfPresent("points", nPoints);
    const idem::cellLocator locator(mesh);
    const meshSearch search(mesh);

    // the same points on every processor: the global box
    boundBox box(mesh.points(), true);
    box.inflate(0.1);
    const scalar cellSize = Foam::cbrt(gAverage(mesh.cellVolumes()));

    label tested = 0, inside = 0, differ = 0;
    auto compare = [&](const point& p, const label hint, const char* what)
    {
        const label exact = search.findCell(p, -1, true);
        const label found = locator.findCell(p, hint);
        ++tested;
        if (exact >= 0) ++inside;
        if (found != exact)
        {
            if (++differ <= 10)
            {
                Pout<< "differs (" << what << "): point " << p << " hint " << hint
                    << " locator " << found << " meshSearch " << exact << endl;
            }
        }
        return exact;
    };

    Random rnd(1234567);
    for (label k = 0; k < nPoints; ++k)
    {
        const point p = box.min() + cmptMultiply(rnd.sample01<vector>(), box.span());
        const label exact = compare(p, -1, "uniform, no hint");
        if (mesh.nCells() > 0)
        {
            compare(p, rnd.position<label>(0, mesh.nCells() - 1), "uniform, random hint");
        }
        if (exact >= 0) compare(p, exact, "uniform, own cell");
    }

    const vectorField& Cf = mesh.faceCentres();
    const vectorField& Sf = mesh.faceAreas();
    const labelList& owner = mesh.faceOwner();
    forAll(Cf, facei)
    {
        const vector n = Sf[facei]/mag(Sf[facei]);
        for (const scalar s : {1e-9, 1e-6, 1e-4, 1e-3, 1e-2})
        {
            for (const scalar sign : {-1.0, 1.0})
            {
                compare(Cf[facei] + sign*s*cellSize*n, owner[facei], "near a face");
            }
        }
    }

    for (label walk = 0; walk < 200 && mesh.nCells() > 0; ++walk)
    {
        const label start = rnd.position<label>(0, mesh.nCells() - 1);
        point p = mesh.cellCentres()[start];
        label hint = start;
        for (label step = 0; step < 100; ++step)
        {
            p += 0.3*cellSize*(2*rnd.sample01<vector>() - vector::one)/Foam::sqrt(3.0);
            const label exact = compare(p, hint, "walk");
            if (exact < 0) break;   // left the processor's cells
            hint = exact;
        }
    }

    reduce(tested, sumOp<label>());
    reduce(inside, sumOp<label>());
    reduce(differ, sumOp<label>());
    Info<< "RESULT cells " << returnReduce(mesh.nCells(), sumOp<label>())
        << " processors " << Pstream::nProcs() << " tested " << tested << " inside "
        << inside << " differ " << differ << endl;
    return differ == 0 ? 0 : 1;
}
