/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::voidFractionModels::centre

Description
    The whole particle volume goes to the cell that holds its centre (CFDEM's
    "centre" model). Cheapest; n jumps when a particle crosses a face. Particles
    larger than a cell, or several centres in one cell, are handled by the
    base class's lower bound: the excess volume and the particles' force
    shares move to neighbouring cells with room (voidFractionModel.H).

Usage
    \verbatim
        voidFractionModel { type centre; minimum 0.1; }
    \endverbatim
    No '<type>Coeffs'.

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef idem_voidFractionModels_centre_H
#define idem_voidFractionModels_centre_H

#include "voidFractionModel.H"

namespace Foam
{
namespace idem
{
namespace voidFractionModels
{

class centre
:
    public voidFractionModel
{
public:

    TypeName("centre");

    centre(const dictionary& dict, const fvMesh& mesh)
    :
        voidFractionModel(typeName, dict, mesh)
    {}

    virtual ~centre() = default;

    virtual void shares
    (
        const point&, const scalar, const label centreCell,
        const cellLocator&, DynamicList<cellWeight>& out
    ) const
    {
        out.append(cellWeight{centreCell, 1.0});
    }
};

} // End namespace voidFractionModels
} // End namespace idem
} // End namespace Foam

#endif
