/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912

Class
    Foam::idem::exchangeLink

Description
    The CFD side's end of the exchange with the DEM process (fix couple/foam),
    for the iDEM coupling model: the transport chosen by 'transport' (only
    through the ExchangeChannel and Transport interfaces of
    foam-coupler/exchange), the rendezvous 'segment', the handshake (the DEM
    side's offer checked against what the models need, a mismatch refused
    through the transport so that the DEM side stops at once with the reason),
    the bounded waits, and the end of the run. Any exchange failure stops the
    run with a message naming the peer, after marking the exchange failed.

    iDEMCoeffs keywords read here: transport, segment, stallTimeout,
    attachTimeout (docs/couplingProperties.md).

SourceFiles
    exchangeLink.C

\*---------------------------------------------------------------------------*/

#ifndef idem_exchangeLink_H
#define idem_exchangeLink_H

// The exchange first: plain C++17, no OpenFOAM macro may touch it
#include "idem/exchange/transport.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "boundBox.H"
#include "dictionary.H"
#include "Time.H"

namespace Foam
{
namespace idem
{

class exchangeLink
{
    std::unique_ptr<::idem::exchange::Transport> transport_;
    std::string address_;
    scalar stallTimeout_;
    scalar attachTimeout_;
    std::unique_ptr<::idem::exchange::ExchangeChannel> channel_;
    bool finished_;
    //- Exchanges so far, and the DEM time of the latest
    label exchanges_;
    scalar lastDemTime_;
    //- idem-run --resume (IDEM_RESUME_EXCHANGE): the coupled run continues a checkpoint
    bool resumed_;

    //- Waits (bounded by attachTimeout) for the DEM side's offer
    ::idem::exchange::FieldSet awaitOffer(const ::idem::exchange::FieldSet& needed) const;

public:

    //- Why an offered field set does not suit the models ("" if it does)
    typedef std::function<std::string(const ::idem::exchange::FieldSet&)> offerCheck;

    //- Reads the keywords of coeffs; the default segment is derived from the case path
    exchangeLink(const dictionary& coeffs, const Time& runTime);

    ~exchangeLink();

    exchangeLink(const exchangeLink&) = delete;
    void operator=(const exchangeLink&) = delete;

    const std::string& address() const { return address_; }
    const char* transportKeyword() const { return transport_->keyword(); }

    //- Attaches to the DEM side's offer if it holds 'needed' and passes 'check';
    //  'region' bounds this processor's cells (a routing transport sends only the
    //  particles inside it)
    void open
    (
        const ::idem::exchange::FieldSet& needed,
        const offerCheck& check,
        const boundBox& region
    );

    //- Attached and the DEM side not finished
    bool live() const { return channel_ && !finished_; }

    //- Waits for the DEM side's particles of this step: its stamp, or nullopt if it
    //  finished (the link is finished then). Stops the run if the DEM time step does
    //  not match the CFD one.
    std::optional<::idem::exchange::StepStamp> awaitDem(const Time& runTime);

    //- Exchanges so far (1 at the first)
    label exchanges() const { return exchanges_; }

    //- Is this the first exchange of the coupled run? Not after a resume: the first
    //  exchange of a resumed run continues the sequence of the run checkpointed.
    bool firstOfCoupledRun() const { return exchanges_ == 1 && !resumed_; }

    ::idem::exchange::ExchangeChannel& channel() { return *channel_; }

    //- The write phase of this CFD step's answer
    void beginWrite(const Time& runTime);
    void endWrite(label written, const Time& runTime);

    //- Marks the exchange failed (the DEM side stops with 'why') and stops the run
    [[noreturn]] void abort(const std::string& why);
};

} // End namespace idem
} // End namespace Foam

#endif
