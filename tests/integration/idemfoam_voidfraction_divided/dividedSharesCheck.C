/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

    dividedSharesCheck: the shares of the 'divided' void-fraction model (the
    whole path the coupling takes: the centre cell from cellLocator, the
    face-plane shortcut, the sample points, their cells) for the balls listed
    in a file, on this case's mesh. Prints each cell's bounding box once
    ("CELL c xmin ymin zmin xmax ymax zmax"), then per ball
    ("BALL i x y z d centreCell") its shares ("SHARE i cell weight"); run.sh
    compares them with the exact volumes of the ball in each cell.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "cellLocator.H"
#include "voidFractionModel.H"

#include <cstdio>
#include <fstream>

int main(int argc, char* argv[])
{
    argList::noParallel();
    argList::addOption("samples", "N", "sample points per ball (default 64)");
    argList::addOption("balls", "file", "lines 'x y z d' (m)");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const label samples = args.getOrDefault<label>("samples", 64);
    dictionary coeffs;
    coeffs.add("samples", samples);
    dictionary dict;
    dict.add("type", word("divided"));
    dict.add("dividedCoeffs", coeffs);
    autoPtr<idem::voidFractionModel> model = idem::voidFractionModel::New(dict, mesh);
    const idem::cellLocator cells(mesh);

    const pointField& pts = mesh.points();
    forAll(mesh.cells(), c)
    {
        const boundBox bb(pts, mesh.cellPoints()[c], false);
        std::printf("CELL %d %.17g %.17g %.17g %.17g %.17g %.17g\n", c, bb.min().x(),
                    bb.min().y(), bb.min().z(), bb.max().x(), bb.max().y(), bb.max().z());
    }

    std::ifstream in(args.get<fileName>("balls"));
    label i = 0;
    scalar x, y, z, d;
    DynamicList<idem::cellWeight> out;
    while (in >> x >> y >> z >> d)
    {
        const point p(x, y, z);
        const label centre = cells.findCell(p, -1);
        std::printf("BALL %d %.17g %.17g %.17g %.17g %d\n", i, x, y, z, d, centre);
        if (centre >= 0)
        {
            out.clear();
            model->shares(p, d, centre, cells, out);
            for (const idem::cellWeight& w : out)
            {
                std::printf("SHARE %d %d %.17g\n", i, w.cell, w.weight);
            }
        }
        ++i;
    }
    std::printf("END %d\n", i);
    return 0;
}
