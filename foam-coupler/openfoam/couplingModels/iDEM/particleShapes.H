/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::particleShapes

Description
    The shape templates of the DEM side's polyhedra, for the projected area A'
    of eq. 17: read from the shapes file that fix couple/foam writes (the
    core's reader, idem/shape/shapes_file.h) the first time a polyhedron is
    coupled, and turned into areas by the core's shape::projectedArea.

    iDEMCoeffs keyword read here: shapes (docs/couplingProperties.md).

SourceFiles
    particleShapes.C

\*---------------------------------------------------------------------------*/

#ifndef idem_particleShapes_H
#define idem_particleShapes_H

// The core first: plain C++17 + Eigen, no OpenFOAM macro may touch it
#include "idem/shape/shapes_file.h"
#include "idem/exchange/fields.h"

#include <string>
#include <vector>

#include "fileName.H"
#include "vector.H"

namespace Foam
{
namespace idem
{

class particleShapes
{
    fileName file_;
    std::vector<::idem::shape::ShapeTemplateFaces> templates_;

public:

    explicit particleShapes(const fileName& file) : file_(file) {}

    //- The file as given in iDEMCoeffs
    const fileName& file() const { return file_; }

    //- Nothing read yet (or a file without templates)
    bool empty() const { return templates_.empty(); }

    label size() const { return label(templates_.size()); }

    //- Reads the file (a relative path is relative to the case 'casePath');
    //  throws ::idem::shape::ShapesFileError
    void read(const fileName& casePath);

    //- A' of template 'shape' with orientation q (body to world) and equivalent
    //  diameter d normal to the unit world direction 'direction' (eq. 17)
    scalar projectedArea
    (
        label shape,
        const ::idem::exchange::Quat& q,
        const vector& direction,
        scalar d
    ) const;

    //- The orientation average S/4 of template 'shape' at diameter d (Cauchy)
    scalar meanProjectedArea(label shape, scalar d) const;
};

} // End namespace idem
} // End namespace Foam

#endif
