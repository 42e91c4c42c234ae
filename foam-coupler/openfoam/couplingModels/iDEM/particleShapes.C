/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "particleShapes.H"

#include "idem/shape/projected_area.h"

#include "messageStream.H"

namespace core = ::idem::shape;


void Foam::idem::particleShapes::read(const fileName& casePath)
{
    fileName path = file_;
    path.expand();
    if (!path.isAbsolute())
    {
        path = casePath/path;
    }
    templates_ = core::readShapesFile(path);
    Info<< "iDEM: " << size() << " shape templates from " << path << endl;
}


Foam::scalar Foam::idem::particleShapes::projectedArea
(
    const label shape,
    const ::idem::exchange::Quat& q,
    const vector& direction,
    const scalar d
) const
{
    const Eigen::Quaterniond orientation(q.w, q.x, q.y, q.z);
    const core::Vec3 dir(direction.x(), direction.y(), direction.z());
    // the templates have unit equivalent diameter
    return core::projectedArea(templates_[shape].faceAreaVectors, orientation, dir)*d*d;
}


Foam::scalar Foam::idem::particleShapes::meanProjectedArea
(
    const label shape,
    const scalar d
) const
{
    return core::meanProjectedArea(templates_[shape].faceAreaVectors)*d*d;
}
