/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "particlePlacement.H"
#include "exchangeLink.H"

namespace ex = ::idem::exchange;


Foam::label Foam::idem::particlePlacement::place
(
    ex::ExchangeChannel& channel,
    const label exchange,
    const cellLocator& cells,
    const voidFractionModel& voidFraction,
    exchangeLink& link,
    const std::int64_t demStep
)
{
    auto presence = channel.presence();
    const auto pos = channel.array<ex::Field::Position>();
    const auto vol = channel.array<ex::Field::Volume>();
    const auto deq = channel.array<ex::Field::EquivalentDiameter>();
    const label capacity = channel.capacity();
    if (label(cellHint_.size()) < capacity) cellHint_.resize(capacity, -1);
    if (label(searched_.size()) < capacity) searched_.resize(capacity, -1);
    if (label(placed_.size()) < capacity) placed_.resize(capacity);
    nextPlacedShares_.clear();

    tags_.clear();
    volumes_.clear();
    first_.clear();
    weights_.clear();
    label outside = 0;
    for (label tag = 1; tag <= capacity; ++tag)
    {
        if (!presence.contains(tag)) continue;
        const point x(pos[tag].x, pos[tag].y, pos[tag].z);
        label& hint = cellHint_[tag - 1];
        label& searched = searched_[tag - 1];
        if (searched >= 0 && searched != exchange - 1) hint = -1;
        searched = exchange;
        lastPlacement& last = placed_[tag - 1];
        const bool still =
            hint >= 0 && last.exchange == exchange - 1 && last.count > 0
         && pos[tag].x == last.position.x && pos[tag].y == last.position.y
         && pos[tag].z == last.position.z && deq[tag] == last.diameter;
        const label cell = still ? hint : cells.findCell(x, hint);
        hint = cell;
        if (cell < 0)
        {
            ++outside;
            continue;
        }
        if (!(vol[tag] > 0) || !(deq[tag] > 0))
        {
            link.abort
            (
                "iDEM: particle " + std::to_string(tag) + " has volume "
              + std::to_string(vol[tag]) + " and equivalent diameter "
              + std::to_string(deq[tag]) + " (DEM step " + std::to_string(demStep)
              + "); both must be > 0"
            );
        }
        tags_.append(tag);
        volumes_.append(vol[tag]);
        const label from = weights_.size();
        first_.append(from);
        if (still)
        {
            for (label k = last.start; k < last.start + last.count; ++k)
            {
                weights_.append(placedShares_[k]);
            }
        }
        else
        {
            voidFraction.shares(x, deq[tag], cell, cells, weights_);
        }
        last.exchange = exchange;
        last.position = pos[tag];
        last.diameter = deq[tag];
        last.start = nextPlacedShares_.size();
        last.count = weights_.size() - from;
        for (label k = from; k < weights_.size(); ++k) nextPlacedShares_.append(weights_[k]);
    }
    first_.append(weights_.size());
    placedShares_.swap(nextPlacedShares_);  // keeps both capacities
    return outside;
}
