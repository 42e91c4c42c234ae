/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/
/*---------------------------------------------------------------------------*\
Class
    Foam::idem::cellLocator

Description
    Which of this processor's cells holds a point, asked once per particle and
    per void-fraction sample at every exchange. The answer is meshSearch's
    (OpenFOAM's tetrahedral point-in-cell test), found cheaply in the common
    cases:
      - a point behind every face plane of a cell, each by more than the
        face's warp, is inside that cell (insideCell: one dot product per
        face, no tetrahedra);
      - a particle that left its cell is mostly in a face neighbour of it:
        those are tried first with the same test;
      - a point outside the bounding box of this processor's mesh is in none
        of its cells: no octree search. On a decomposed case this is every
        other processor's particle, which each processor sees in the shared
        segment at every exchange.
    Only a point near a face (within its warp) or farther than one cell from
    the hint goes to the exact test and the octree. (Not to meshSearch's walk
    from a seed cell, which the coupling used before: it follows the nearest
    cell centre and can end at -1 beside the right cell on warped cells.)

SourceFiles
    cellLocator.C

\*---------------------------------------------------------------------------*/

#ifndef idem_cellLocator_H
#define idem_cellLocator_H

#include "polyMesh.H"
#include "meshSearch.H"
#include "boundBox.H"

namespace Foam
{
namespace idem
{

class cellLocator
{
    const polyMesh& mesh_;

    //- Per face: the unit normal (owner -> neighbour) and the largest distance of its
    //  points from its mean plane
    vectorField faceNormal_;
    scalarField faceWarp_;

    //- This processor's points' bounding box
    boundBox bounds_;

    meshSearch search_;

public:

    explicit cellLocator(const polyMesh& mesh);

    //- True if the ball (x, R) lies behind every face plane of cell c, each by more than
    //  the face's warp: then x (and the whole ball) is inside c. False means "near a
    //  face or outside" (R = 0 tests the point).
    bool insideCell(const point& x, const scalar R, const label c) const;

    //- The cell of this processor holding x, or -1 if none does; hint: a cell x is
    //  likely in or next to (-1: none known)
    label findCell(const point& x, const label hint) const;
};

} // End namespace idem
} // End namespace Foam

#endif
