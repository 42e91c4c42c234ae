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
    const label nCells = mesh_.nCells();
    const label nParticles = volumes.size();
    placement result{0, 0, 0};

    // 1. Solid volume per cell from the model's shares
    scalarField solid(nCells, Zero);
    for (label i = 0; i < nParticles; ++i)
    {
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            solid[weights[k].cell] += weights[k].weight*volumes[i];
        }
    }

    // 2. The lower bound n >= minimum: room (1 - minimum) V_c per cell. The excess of an
    //    over-full cell (a particle larger than a cell, centres crowded in one cell, a dense
    //    pack) goes to the cells with free room within 1, 2, ... 'redistributionSweeps'
    //    face-neighbour layers, in proportion to their free room. All sources claim at once
    //    each round and a cell claimed beyond its room grants in proportion, so the result
    //    does not depend on the cell numbering. A receiving cell never exceeds its room and
    //    a source never receives: each source's content is split once (plan below).
    const scalarField room((1 - minimum_)*V);
    scalarField freeRoom(max(room - solid, scalar(0)));

    DynamicList<label> sources;
    forAll(solid, c)
    {
        if (solid[c] > room[c]) sources.append(c);
    }
    if (sources.empty())
    {
        n.primitiveFieldRef() = 1 - solid/V;
        n.correctBoundaryConditions();
        return result;
    }
    result.spreadCells = sources.size();

    const labelListList& cellCells = mesh_.cellCells();
    const label S = sources.size();
    List<scalar> demand(S);
    List<DynamicList<label>> reached(S);       // BFS order, the source first
    labelList layerBegin(S, 0);                // where the outermost layer of reached[s] begins
    List<DynamicList<cellWeight>> plan(S);     // (receiver, volume received) per source
    labelList mark(nCells, -1);                // last source that visited a cell
    forAll(sources, s)
    {
        demand[s] = solid[sources[s]] - room[sources[s]];
        reached[s].append(sources[s]);
    }

    scalarField request(nCells, Zero);
    for (label radius = 1; radius <= sweeps_; ++radius)
    {
        if (!(sum(freeRoom) > 0)) break;        // no room left on this processor
        // grow every unsatisfied source by one layer; sum its candidates' free room
        List<scalar> reachFree(S, Zero);
        bool pending = false;
        forAll(sources, s)
        {
            if (!(demand[s] > 0)) continue;
            DynamicList<label>& R = reached[s];
            for (const label c : R) mark[c] = s;
            const label oldEnd = R.size();
            for (label k = layerBegin[s]; k < oldEnd; ++k)
            {
                for (const label nb : cellCells[R[k]])
                {
                    if (mark[nb] != s) { mark[nb] = s; R.append(nb); }
                }
            }
            layerBegin[s] = oldEnd;     // the next round grows from the new layer only
            for (label k = 1; k < R.size(); ++k) reachFree[s] += freeRoom[R[k]];
            if (reachFree[s] > 0) pending = true;
        }
        if (!pending) continue;

        // claims, and what each claimed cell can grant
        request = 0;
        forAll(sources, s)
        {
            if (!(demand[s] > 0) || !(reachFree[s] > 0)) continue;
            const scalar want = min(demand[s], reachFree[s]);
            const DynamicList<label>& R = reached[s];
            for (label k = 1; k < R.size(); ++k)
            {
                request[R[k]] += want*freeRoom[R[k]]/reachFree[s];
            }
        }
        scalarField grant(nCells, scalar(1));
        forAll(request, c)
        {
            if (request[c] > freeRoom[c]) grant[c] = freeRoom[c]/request[c];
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
                const scalar v = want*freeRoom[c]/reachFree[s]*grant[c];
                if (!(v > 0)) continue;
                plan[s].append(cellWeight{c, v});
                given += v;
            }
            demand[s] -= given;
        }
        // the free room left (after all claims, so the rounds stay order-independent)
        forAll(request, c)
        {
            if (request[c] > 0) freeRoom[c] = max(freeRoom[c] - request[c]*grant[c], scalar(0));
        }
        bool left = false;
        forAll(sources, s) { if (demand[s] > 1e-12*room[sources[s]]) left = true; else demand[s] = 0; }
        if (!left) break;
    }

    // 3. Move the particles' shares by the plan: a share w of a particle in source cell c
    //    becomes w*(kept/solid_c) in c and w*(received_r/solid_c) in each receiver r. The
    //    drag and the fluid state at the particle use the same shares, so the force a cell
    //    gives the fluid stays exactly minus the force on the particles.
    labelList sourceOf(nCells, -1);
    List<scalar> moved(S, Zero);
    forAll(sources, s)
    {
        sourceOf[sources[s]] = s;
        // merge the rounds' entries per receiver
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
            for (const cellWeight& g : plan[s]) add(g.cell, w*g.weight/solid[c]);
        }
    }
    newFirst.append(newWeights.size());
    first.transfer(newFirst);
    weights.transfer(newWeights);

    // 4. Solid volume from the moved shares; what could not be placed is clipped
    solid = Zero;
    for (label i = 0; i < nParticles; ++i)
    {
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            solid[weights[k].cell] += weights[k].weight*volumes[i];
        }
    }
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

    n.primitiveFieldRef() = 1 - solid/V;
    n.correctBoundaryConditions();

    return result;
}

