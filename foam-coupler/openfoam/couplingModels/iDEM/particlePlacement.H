/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::particlePlacement

Description
    Which of this processor's cells hold the DEM side's particles, and each
    particle's cell shares from the void-fraction model: the particle lists of
    one coupling step (tags, volumes, shares) and, per tag, the cell last found
    (the hint of the next search).

    A particle that has not moved since the last exchange (a frozen skeleton)
    keeps its cell and its shares as the void-fraction model gave them (before
    any spreading), so that its placement costs nothing.

SourceFiles
    particlePlacement.C

\*---------------------------------------------------------------------------*/

#ifndef idem_particlePlacement_H
#define idem_particlePlacement_H

// The exchange first: plain C++17, no OpenFOAM macro may touch it
#include "idem/exchange/channel.h"

#include <vector>

#include "voidFractionModel.H"
#include "cellLocator.H"

namespace Foam
{
namespace idem
{

class exchangeLink;

class particlePlacement
{
    // This step's particles (this processor's), in tag order

        DynamicList<label> tags_;
        DynamicList<scalar> volumes_;
        //- Shares of particle i: weights_[first_[i] .. first_[i+1]-1]
        DynamicList<label> first_;
        DynamicList<cellWeight> weights_;

    // Per tag (index tag - 1)

        //- The cell that held it at the last exchange (-1: none)
        std::vector<label> cellHint_;
        //- Per tag: the exchange of the latest search on this processor (-1: none in
        //  this run). A transport that routes particles (mpi) shows a processor only
        //  those near it: a tag that missed an exchange here had left, and searches
        //  afresh, as with shm, where every processor searches every tag every time
        //  (and finds none of its cells for a particle elsewhere).
        std::vector<label> searched_;

        //- The exchange that last placed it, its centre and diameter then, and
        //  where its shares lie in placedShares_
        struct lastPlacement
        {
            label exchange = -1;
            ::idem::exchange::Vec3 position{0, 0, 0};
            scalar diameter = 0;
            label start = 0;
            label count = 0;
        };
        std::vector<lastPlacement> placed_;
        DynamicList<cellWeight> placedShares_;
        DynamicList<cellWeight> nextPlacedShares_;

public:

    //- Places the particles present in this exchange (number 'exchange', 1 at the
    //  first); returns how many lie outside this processor's cells. Stops the run
    //  (link.abort) on a particle without volume or diameter.
    label place
    (
        ::idem::exchange::ExchangeChannel& channel,
        label exchange,
        const cellLocator& cells,
        const voidFractionModel& voidFraction,
        exchangeLink& link,
        const std::int64_t demStep
    );

    const DynamicList<label>& tags() const { return tags_; }
    const DynamicList<scalar>& volumes() const { return volumes_; }

    //- For voidFractionModel::setVoidfraction, which may move shares
    DynamicList<label>& first() { return first_; }
    DynamicList<cellWeight>& weights() { return weights_; }
    const DynamicList<label>& first() const { return first_; }
    const DynamicList<cellWeight>& weights() const { return weights_; }

    //- The cell found for tag at this exchange (-1: outside this processor)
    label cellOf(const label tag) const { return cellHint_[tag - 1]; }

    //- The cells of the latest exchange by tag, the start of the next search: a centre on a
    //  face (within the locator's tolerance) lies in both cells and the search answers the
    //  hint, so a resumed run needs them to place as the uninterrupted one (checkpoints)
    const std::vector<label>& cellHints() const { return cellHint_; }
    void setCellHints(std::vector<label> hints) { cellHint_ = std::move(hints); }
};

} // End namespace idem
} // End namespace Foam

#endif
