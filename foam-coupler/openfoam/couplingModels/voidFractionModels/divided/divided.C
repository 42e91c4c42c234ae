/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "divided.H"
#include "cellLocator.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace idem
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
}
}


namespace
{

// Fractional part of a non-negative number
inline Foam::scalar frac(const Foam::scalar a) { return a - std::floor(a); }

} // End anonymous namespace


Foam::List<Foam::vector>
Foam::idem::voidFractionModels::divided::unitBallSamples(const label N)
{
    // N/2 points p_i in the upper half ball and their mirrors -p_i (odd N: the centre too).
    // The three coordinates of p_i come from three independent sequences in i, so the
    // radius, the height and the azimuth are uncorrelated:
    //   height  z_i = (i + 1/2)/M                 equal-area bands of the hemisphere
    //   azimuth phi_i = 2 pi frac((i + 1/2)/g)     g = golden ratio (Fibonacci spiral)
    //   radius  r_i = ((rank_i + 1/2)/M)^(1/3)    equal-volume shells; rank_i = rank of
    //                                              frac(1/2 + i/p^2), p = plastic number
    // Radius and height must not follow one index: the inner points would sit at the top and
    // the outer ones at the bottom (centroid 0.107 R below the centre with r and z both from
    // k, a bias of the shares along z). The mirror pairs put the centroid exactly at the
    // centre in every direction, so the share of a face's side averaged over the face's
    // position is exact; with the offset 1/2 in phi (irrational multiples of 2 pi) no point
    // lies exactly on a coordinate plane through the centre, so a ball centred on a face of
    // an axis-aligned mesh has no point on it (such a point would count for the centre cell).
    const scalar golden = 0.5*(1 + Foam::sqrt(5.0));
    const scalar plastic = 1.32471795724474602596;
    const label M = N/2;
    List<scalar> key(M);
    forAll(key, i) key[i] = frac(0.5 + i/(plastic*plastic));
    labelList order(M);
    forAll(order, i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](label a, label b) { return key[a] < key[b]; });
    labelList rank(M);
    forAll(order, k) rank[order[k]] = k;

    List<vector> points(N, Zero);       // odd N: the last one stays the centre
    for (label i = 0; i < M; ++i)
    {
        const scalar r = Foam::cbrt((rank[i] + 0.5)/M);
        const scalar z = (i + 0.5)/M;
        const scalar rho = Foam::sqrt(max(1 - z*z, scalar(0)));
        const scalar phi = constant::mathematical::twoPi*frac((i + 0.5)/golden);
        const vector p = r*vector(rho*Foam::cos(phi), rho*Foam::sin(phi), z);
        points[2*i] = p;
        points[2*i + 1] = -p;
    }
    return points;
}


Foam::idem::voidFractionModels::divided::divided
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    voidFractionModel(typeName, dict, mesh),
    unitPoints_(coeffs_.lookupOrDefault<label>("samples", 64)),
    radiusFactor_(coeffs_.lookupOrDefault<scalar>("radiusFactor", 1))
{
    const label N = unitPoints_.size();
    if (N < 1 || !(radiusFactor_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "divided: 'samples' must be >= 1 and 'radiusFactor' > 0; got samples "
            << N << ", radiusFactor " << radiusFactor_ << exit(FatalIOError);
    }
    unitPoints_ = unitBallSamples(N);
}


void Foam::idem::voidFractionModels::divided::shares
(
    const point& x,
    const scalar d,
    const label centreCell,
    const cellLocator& cells,
    DynamicList<cellWeight>& out
) const
{
    const label start = out.size();
    const scalar w = 1.0/unitPoints_.size();
    const scalar R = 0.5*d*radiusFactor_;
    if (cells.insideCell(x, R, centreCell))
    {
        out.append(cellWeight{centreCell, 1});
        return;
    }

    for (const vector& u : unitPoints_)
    {
        const point p = x + R*u;
        // the centre cell as the hint: a point on one of its faces is held by both cells
        // and findCell answers the hint
        label cell = cells.findCell(p, centreCell);
        if (cell < 0) cell = centreCell;   // outside this processor's cells: keep the volume here
        // merge with an existing share of this particle
        bool merged = false;
        for (label k = start; k < out.size(); ++k)
        {
            if (out[k].cell == cell) { out[k].weight += w; merged = true; break; }
        }
        if (!merged) out.append(cellWeight{cell, w});
    }
}
