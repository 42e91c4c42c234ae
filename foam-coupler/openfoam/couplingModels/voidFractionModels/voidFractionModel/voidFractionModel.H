/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::voidFractionModel

Description
    Base class of the void-fraction (porosity) models of the iDEM coupling
    model. A model is ONE function: how a particle's volume is shared among
    cells, as a list of (cell, weight) with weights summing to 1. The base does
    the rest once for all models:

      - solid volume of cell c:  Vs_c = sum_i w_ic V_i,  n_c = 1 - Vs_c/V_c
        (the porosity n of eqs. 1-2 of the seed paper);
      - the lower bound n >= minimum: a cell whose solid volume would exceed
        (1 - minimum) V_c (a particle larger than a cell, centres crowded in one
        cell, a dense pack) passes the excess to the cells with free room within
        1, 2, ... 'redistributionSweeps' face-neighbour layers, in proportion to
        their free room (all over-full cells claim at once, so the result does
        not depend on the cell numbering). The shares of the particles in that
        cell move with the volume, so the total particle volume is conserved as
        long as there is room on this processor; what cannot be placed is
        clipped (n = minimum there) and reported in the log;
      - the same (moved) weights are used by the particle loop for the fluid
        state at the particle and for sharing the particle's reaction force
        among cells, so the momentum given to the fluid is exactly minus the
        force on the particles, and a cell's drag density matches its n.

    See docs/couplingProperties.md, "voidFractionModel sub-dictionary".

Usage
    In iDEMCoeffs of constant/couplingProperties:
    \verbatim
        voidFractionModel
        {
            type     divided;      // centre | divided
            minimum  0.1;          // lower bound of n
            redistributionSweeps 20;
            <type>Coeffs { ... }   // model specific
        }
    \endverbatim

    \table
        Property | Description                          | Type   | Required | Default
        type     | centre or divided                    | word   | yes |
        minimum  | lower bound of the void fraction, in (0, 1) | scalar | no  | 0.1
        redistributionSweeps | face-neighbour layers the excess may travel, >= 0 | label | no | 20
    \endtable

SourceFiles
    voidFractionModel.C

\*---------------------------------------------------------------------------*/

#ifndef idem_voidFractionModel_H
#define idem_voidFractionModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "DynamicList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace idem
{
class cellLocator;

//- One share of a particle: cell index and fraction of the particle's volume
struct cellWeight
{
    label cell;
    scalar weight;
};


class voidFractionModel
{
protected:

    const fvMesh& mesh_;

    //- The '<type>Coeffs' sub-dictionary (empty if absent)
    const dictionary coeffs_;

    //- Lower bound of the void fraction
    const scalar minimum_;

    //- Maximum number of neighbour sweeps for the excess volume
    const label sweeps_;

public:

    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidFractionModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    voidFractionModel(const word& type, const dictionary& dict, const fvMesh& mesh);

    //- Select by the 'type' entry of dict; a miss lists the valid types
    static autoPtr<voidFractionModel> New(const dictionary& dict, const fvMesh& mesh);

    virtual ~voidFractionModel() = default;

    //- The model: append the (cell, weight) shares of a particle of centre x,
    //  equivalent diameter d, whose centre lies in cell centreCell (of this
    //  processor). Weights must sum to 1.
    virtual void shares
    (
        const point& x,
        const scalar d,
        const label centreCell,
        const cellLocator& cells,
        DynamicList<cellWeight>& out
    ) const = 0;

    //- Lower bound of n
    scalar minimum() const { return minimum_; }

    //- What setVoidfraction had to do to keep n >= minimum
    struct placement
    {
        //- Solid volume that could not be placed (clipped) [m^3]
        scalar lost;
        //- Cells whose excess over (1 - minimum) V_c was moved to neighbours
        label spreadCells;
        //- Cells left at n = minimum with volume clipped (no room within reach)
        label clampedCells;
    };

    //- n from the particles' volumes and shares (weights[first[i] .. first[i+1]-1]
    //  belong to particle i). The shares of particles in over-full cells are moved
    //  to the cells that take their excess volume (so the force shares follow the
    //  volume); first and weights are rewritten then.
    placement setVoidfraction
    (
        const UList<scalar>& volumes,
        DynamicList<label>& first,
        DynamicList<cellWeight>& weights,
        volScalarField& n
    ) const;

    //- Maximum number of face-neighbour layers the excess may travel
    label redistributionSweeps() const { return sweeps_; }
};

} // End namespace idem
} // End namespace Foam

#endif
