/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::voidFractionModels::divided

Description
    The particle volume is spread over the cells that its sphere overlaps, by
    sub-sampling: 'samples' points of equal volume share fill a ball of radius
    radiusFactor x d/2 around the centre, and each gives 1/N of the volume to
    the cell it lies in (unitBallSamples: mirror pairs u, -u; radius, height
    and azimuth from three uncorrelated sequences, so the points' centroid is
    the centre and no direction is favoured). A point on a face (held by both
    cells) counts for the centre cell; points outside this processor's cells
    give their share to the centre cell, so the volume is conserved. A ball
    that lies behind every face of its centre cell (the face's plane farther
    than the ball radius plus the face's warp) gives the whole volume to that
    cell at once: every sample point would land there, so the result is the
    same and the N point-location tests are skipped (the fines of the
    suffusion scene, 0.5-1.3 mm in 12 mm cells, nearly always).
    tests/integration/idemfoam_voidfraction_divided checks the shares against
    the exact volumes of the ball on either side of faces, edges and corners.
    With radiusFactor 1 the ball is the equivalent sphere (a
    polyhedron's bounding sphere is not sent; radiusFactor = bounding/equivalent
    radius approximates it).

Usage
    \verbatim
        voidFractionModel
        {
            type     divided;
            dividedCoeffs { samples 64; radiusFactor 1; }
        }
    \endverbatim

    \table
        Property     | Description                         | Type   | Required | Default
        samples      | sub-sampling points per particle    | label  | no  | 64
        radiusFactor | ball radius / equivalent radius     | scalar | no  | 1
    \endtable

SourceFiles
    divided.C

\*---------------------------------------------------------------------------*/

#ifndef idem_voidFractionModels_divided_H
#define idem_voidFractionModels_divided_H

#include "voidFractionModel.H"

namespace Foam
{
namespace idem
{
namespace voidFractionModels
{

class divided
:
    public voidFractionModel
{
    //- Sample points in the unit ball, equal volume each
    List<vector> unitPoints_;

    //- Ball radius over the equivalent radius
    scalar radiusFactor_;

public:

    TypeName("divided");

    //- N points of equal volume share in the unit ball (see Description)
    static List<vector> unitBallSamples(const label N);

    divided(const dictionary& dict, const fvMesh& mesh);

    virtual ~divided() = default;

    virtual void shares
    (
        const point& x, const scalar d, const label centreCell,
        const cellLocator& cells, DynamicList<cellWeight>& out
    ) const;
};

} // End namespace voidFractionModels
} // End namespace idem
} // End namespace Foam

#endif
