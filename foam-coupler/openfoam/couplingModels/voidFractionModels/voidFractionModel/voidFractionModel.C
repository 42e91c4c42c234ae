/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "voidFractionModel.H"

namespace Foam
{
namespace idem
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}
}


Foam::idem::voidFractionModel::voidFractionModel
(
    const word& type,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    coeffs_(dict.optionalSubDict(type + "Coeffs")),
    minimum_(dict.lookupOrDefault<scalar>("minimum", 0.1)),
    sweeps_(dict.lookupOrDefault<label>("redistributionSweeps", 20))
{
    if (!(minimum_ > 0 && minimum_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "voidFractionModel: 'minimum' must lie in (0, 1), got " << minimum_
            << exit(FatalIOError);
    }
    if (sweeps_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "voidFractionModel: 'redistributionSweeps' must be >= 0, got " << sweeps_
            << exit(FatalIOError);
    }
}


Foam::autoPtr<Foam::idem::voidFractionModel> Foam::idem::voidFractionModel::New
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    const word modelType(dict.get<word>("type"));

    Info<< "    void-fraction model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "voidFractionModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<voidFractionModel>(cstrIter()(dict, mesh));
}


namespace
{
using namespace Foam;
using idem::cellWeight;

// Solid volume per cell, Vs_c = sum_i w_ic V_i (weights[first[i] .. first[i+1]-1] of particle i)
scalarField solidVolumes
(
    const label nCells,
    const UList<scalar>& volumes,
    const UList<label>& first,
    const UList<cellWeight>& weights
)
{
    scalarField solid(nCells, Zero);
    forAll(volumes, i)
    {
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            solid[weights[k].cell] += weights[k].weight*volumes[i];
        }
    }
    return solid;
}


// The over-full cells (solid volume above their room) and the plan that empties them: per
// source, the (receiver, volume received) entries, merged per receiver. The excess goes to the
// cells with free room within 1, 2, ... 'sweeps' face-neighbour layers, in proportion to their
// free room. All sources claim at once each round and a cell claimed beyond its room grants in
// proportion, so the result does not depend on the cell numbering. A receiving cell never
// exceeds its room and a source never receives: each source's content is split once.
class spreadPlan
{
    const labelListList& cellCells_;
    const scalarField& room_;
    scalarField freeRoom_;

public:

    DynamicList<label> sources;
    List<scalar> demand;                  // excess still to place, per source
    List<DynamicList<label>> reached;     // BFS order, the source first
    labelList layerBegin;                 // where the outermost layer of reached[s] begins
    List<DynamicList<cellWeight>> plan;   // (receiver, volume received) per source
    List<scalar> moved;                   // the volume that leaves each source

    spreadPlan(const labelListList& cellCells, const scalarField& solid, const scalarField& room)
    :
        cellCells_(cellCells),
        room_(room),
        freeRoom_(max(room - solid, scalar(0)))
    {
        forAll(solid, c)
        {
            if (solid[c] > room[c]) sources.append(c);
        }
        const label S = sources.size();
        demand.setSize(S);
        reached.setSize(S);
        layerBegin.setSize(S, 0);
        plan.setSize(S);
        moved.setSize(S, Zero);
        forAll(sources, s)
        {
            demand[s] = solid[sources[s]] - room[sources[s]];
            reached[s].append(sources[s]);
        }
    }

    // Every unsatisfied source grows by one face-neighbour layer; the free room it reaches
    // (the source itself excluded). False if no source reaches any free room.
    bool grow(labelList& mark, List<scalar>& reachFree)
    {
        reachFree = scalar(0);
        bool pending = false;
        forAll(sources, s)
        {
            if (!(demand[s] > 0)) continue;
            DynamicList<label>& R = reached[s];
            for (const label c : R) mark[c] = s;
            const label oldEnd = R.size();
            for (label k = layerBegin[s]; k < oldEnd; ++k)
            {
                for (const label nb : cellCells_[R[k]])
                {
                    if (mark[nb] != s) { mark[nb] = s; R.append(nb); }
                }
            }
            layerBegin[s] = oldEnd;     // the next round grows from the new layer only
            for (label k = 1; k < R.size(); ++k) reachFree[s] += freeRoom_[R[k]];
            if (reachFree[s] > 0) pending = true;
        }
        return pending;
    }

    // One round of claims: each source asks its reached cells in proportion to their free
    // room; a cell asked for more than it has grants in proportion. True while some source
    // still has excess to place.
    bool claim(const List<scalar>& reachFree, scalarField& request)
    {
        request = 0;
        forAll(sources, s)
        {
            if (!(demand[s] > 0) || !(reachFree[s] > 0)) continue;
            const scalar want = min(demand[s], reachFree[s]);
            const DynamicList<label>& R = reached[s];
            for (label k = 1; k < R.size(); ++k)
            {
                request[R[k]] += want*freeRoom_[R[k]]/reachFree[s];
            }
        }
        scalarField grant(request.size(), scalar(1));
        forAll(request, c)
        {
            if (request[c] > freeRoom_[c]) grant[c] = freeRoom_[c]/request[c];
        }
        forAll(sources, s)
        {
            if (!(demand[s] > 0) || !(reachFree[s] > 0)) continue;
            const scalar want = min(demand[s], reachFree[s]);
            const DynamicList<label>& R = reached[s];
            scalar given = 0;
            for (label k = 1; k < R.size(); ++k)
            {
                const label c = R[k];
                const scalar v = want*freeRoom_[c]/reachFree[s]*grant[c];
                if (!(v > 0)) continue;
                plan[s].append(cellWeight{c, v});
                given += v;
            }
            demand[s] -= given;
        }
        // the free room left (after all claims, so the rounds stay order-independent)
        forAll(request, c)
        {
            if (request[c] > 0) freeRoom_[c] = max(freeRoom_[c] - request[c]*grant[c], scalar(0));
        }
        bool left = false;
        forAll(sources, s)
        {
            if (demand[s] > 1e-12*room_[sources[s]]) left = true;
            else demand[s] = 0;
        }
        return left;
    }

    // Up to 'sweeps' rounds of grow + claim, then the entries merged per receiver
    void run(const label sweeps)
    {
        const label nCells = room_.size();
        labelList mark(nCells, -1);                // last source that visited a cell
        List<scalar> reachFree(sources.size());
        scalarField request(nCells, Zero);
        for (label radius = 1; radius <= sweeps; ++radius)
        {
            if (!(sum(freeRoom_) > 0)) break;        // no room left on this processor
            if (!grow(mark, reachFree)) continue;
            if (!claim(reachFree, request)) break;
        }
        forAll(plan, s)
        {
            DynamicList<cellWeight> merged;
            for (const cellWeight& g : plan[s])
            {
                bool found = false;
                for (cellWeight& m : merged)
                {
                    if (m.cell == g.cell) { m.weight += g.weight; found = true; break; }
                }
                if (!found) merged.append(g);
                moved[s] += g.weight;
            }
            plan[s].transfer(merged);
        }
    }
};


// Moves the particles' shares by the plan: a share w of a particle in source cell c becomes
// w*(kept/solid_c) in c and w*(received_r/solid_c) in each receiver r. The drag and the fluid
// state at the particle use the same shares, so the force a cell gives the fluid stays exactly
// minus the force on the particles.
void moveShares
(
    const spreadPlan& spread,
    const scalarField& solid,
    DynamicList<label>& first,
    DynamicList<cellWeight>& weights
)
{
    const label nParticles = first.size() - 1;
    const List<scalar>& moved = spread.moved;
    labelList sourceOf(solid.size(), -1);
    forAll(spread.sources, s) sourceOf[spread.sources[s]] = s;

    DynamicList<label> newFirst(nParticles + 1);
    DynamicList<cellWeight> newWeights(weights.size());
    for (label i = 0; i < nParticles; ++i)
    {
        const label start = newWeights.size();
        newFirst.append(start);
        auto add = [&](const label cell, const scalar w)
        {
            if (!(w > 0)) return;
            for (label k = start; k < newWeights.size(); ++k)
            {
                if (newWeights[k].cell == cell) { newWeights[k].weight += w; return; }
            }
            newWeights.append(cellWeight{cell, w});
        };
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            const label c = weights[k].cell;
            const scalar w = weights[k].weight;
            const label s = sourceOf[c];
            if (s < 0 || !(moved[s] > 0)) { add(c, w); continue; }
            // plan entries are volumes: as fractions of the cell's content solid_c
            add(c, w*(1 - moved[s]/solid[c]));
            for (const cellWeight& g : spread.plan[s]) add(g.cell, w*g.weight/solid[c]);
        }
    }
    newFirst.append(newWeights.size());
    first.transfer(newFirst);
    weights.transfer(newWeights);
}

} // End anonymous namespace


Foam::idem::voidFractionModel::placement
Foam::idem::voidFractionModel::setVoidfraction
(
    const UList<scalar>& volumes,
    DynamicList<label>& first,
    DynamicList<cellWeight>& weights,
    volScalarField& n
) const
{
    const scalarField& V = mesh_.V();
    placement result{0, 0, 0};

    // 1. Solid volume per cell from the model's shares
    scalarField solid(solidVolumes(mesh_.nCells(), volumes, first, weights));

    // 2. The lower bound n >= minimum: room (1 - minimum) V_c per cell; the excess of an
    //    over-full cell (a particle larger than a cell, centres crowded in one cell, a dense
    //    pack) is spread over the free room nearby (spreadPlan)
    const scalarField room((1 - minimum_)*V);
    spreadPlan spread(mesh_.cellCells(), solid, room);
    if (spread.sources.size())
    {
        result.spreadCells = spread.sources.size();
        spread.run(sweeps_);

        // 3. The particles' shares follow the volume
        moveShares(spread, solid, first, weights);

        // 4. Solid volume from the moved shares; what could not be placed is clipped
        solid = solidVolumes(mesh_.nCells(), volumes, first, weights);
        forAll(solid, c)
        {
            // rounding of the moved shares: 1e-12 of the cell volume is no clamp
            if (solid[c] > room[c])
            {
                if (solid[c] - room[c] > 1e-12*V[c])
                {
                    result.lost += solid[c] - room[c];
                    ++result.clampedCells;
                }
                solid[c] = room[c];
            }
        }
    }

    n.primitiveFieldRef() = 1 - solid/V;
    n.correctBoundaryConditions();
    return result;
}
