/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "exchangeLink.H"

#include "idem/exchange/checkpoint.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include "Pstream.H"

namespace ex = ::idem::exchange;


Foam::idem::exchangeLink::exchangeLink(const dictionary& coeffs, const Time& runTime)
:
    stallTimeout_(coeffs.lookupOrDefault<scalar>("stallTimeout", 10)),
    attachTimeout_(coeffs.lookupOrDefault<scalar>("attachTimeout", 60)),
    finished_(false),
    exchanges_(0),
    lastDemTime_(0),
    resumed_(false)
{
    const word transport(coeffs.lookupOrDefault<word>("transport", word::null));
    try
    {
        transport_ = ex::makeTransport(ex::chosenTransport(transport));
    }
    catch (const ex::ExchangeError& e)
    {
        FatalIOErrorInFunction(coeffs)
            << "iDEM: "
            << (
                   transport.empty()
                 ? std::string("transport (IDEM_TRANSPORT)")
                 : "'transport " + std::string(transport) + "'"
               ).c_str()
            << ": " << e.what() << exit(FatalIOError);
    }
    try
    {
        resumed_ = ex::resumeExchangeFromEnvironment() >= 0;
    }
    catch (const ex::ExchangeError& e)
    {
        FatalErrorInFunction << "iDEM: " << e.what() << exit(FatalError);
    }
    if (!(stallTimeout_ > 0) || !(attachTimeout_ > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "iDEM: stallTimeout and attachTimeout must be > 0 s; got "
            << stallTimeout_ << " and " << attachTimeout_ << exit(FatalIOError);
    }
    address_ = coeffs.lookupOrDefault<word>("segment", word::null);
    if (address_.empty())
    {
        address_ = transport_->defaultAddress(runTime.rootPath()/runTime.globalCaseName());
    }
    const std::string problem = transport_->addressProblem(address_);
    if (!problem.empty())
    {
        FatalIOErrorInFunction(coeffs)
            << "iDEM: 'segment': " << problem.c_str() << " (transport "
            << transport_->keyword() << ")" << exit(FatalIOError);
    }
}


Foam::idem::exchangeLink::~exchangeLink()
{
    if (channel_ && !finished_)
    {
        try { channel_->finish(); } catch (...) {}
    }
    channel_.reset();
}


ex::FieldSet Foam::idem::exchangeLink::awaitOffer(const ex::FieldSet& needed) const
{
    Info<< "iDEM: waiting up to " << attachTimeout_ << " s for the DEM side to create "
        << address_.c_str() << " (fields needed: " << needed.toString().c_str() << ")"
        << nl << endl;

    const auto deadline = std::chrono::steady_clock::now()
      + std::chrono::milliseconds(label(1000*attachTimeout_));
    std::optional<ex::FieldSet> offered;
    while (!(offered = transport_->offeredFields(address_)))
    {
        if (ex::launcherPeerExited())
        {
            FatalErrorInFunction
                << "iDEM: the DEM side (pid " << ex::launcherPeerPid() << ", IDEM_PEER_PID)"
                << " exited before creating the exchange segment " << address_.c_str()
                << "; see its log." << exit(FatalError);
        }
        if (std::chrono::steady_clock::now() > deadline)
        {
            FatalErrorInFunction
                << "iDEM: the DEM side did not create the exchange segment "
                << address_.c_str() << " within attachTimeout " << attachTimeout_
                << " s. Start liggghts-idem with 'fix ... couple/foam segment "
                << address_.c_str() << " ...' (idem-run does it)." << exit(FatalError);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return *offered;
}


void Foam::idem::exchangeLink::open
(
    const ex::FieldSet& needed,
    const offerCheck& check,
    const boundBox& region
)
{
    const ex::FieldSet offered = awaitOffer(needed);
    ex::Participant who{ex::Side::Cfd, Pstream::myProcNo(), Pstream::nProcs(), {}};
    who.region = ex::Region
    {
        {region.min().x(), region.min().y(), region.min().z()},
        {region.max().x(), region.max().y(), region.max().z()}
    };
    const std::string problem = check(offered);
    if (!problem.empty())
    {
        // told to the DEM side, so that it stops at once with this reason instead of
        // waiting out its attach timeout
        transport_->reject(address_, who, "idemFoam (CFD) rejected the layout: " + problem);
        FatalErrorInFunction << problem.c_str() << exit(FatalError);
    }

    ex::ChannelOptions options;
    options.stallTimeout = std::chrono::milliseconds(label(1000*stallTimeout_));
    options.attachTimeout = std::chrono::milliseconds(label(1000*attachTimeout_));
    try
    {
        channel_ = transport_->open(address_, who, offered, options);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "iDEM: cannot open the exchange segment: " << e.what() << exit(FatalError);
    }
    Info<< "iDEM: attached to " << address_.c_str() << " carrying "
        << channel_->fields().toString().c_str() << nl << endl;
}


std::optional<ex::StepStamp> Foam::idem::exchangeLink::awaitDem(const Time& runTime)
{
    std::optional<ex::StepStamp> dem;
    try
    {
        dem = channel_->awaitPeer();
    }
    catch (const std::exception& e)
    {
        abort(std::string("iDEM at CFD time ") + runTime.timeName() + ": " + e.what());
    }
    if (!dem)
    {
        Info<< "iDEM: the DEM side finished; the fluid run ends at time "
            << runTime.timeName() << nl << endl;
        finished_ = true;
        channel_->finish();
        return dem;
    }
    const scalar dt = runTime.deltaTValue();
    if (exchanges_ > 0 && mag((dem->time - lastDemTime_) - dt) > 1e-6*dt)
    {
        abort
        (
            "iDEM: the DEM side advanced " + std::to_string(dem->time - lastDemTime_)
          + " s between two exchanges (DEM step " + std::to_string(dem->step)
          + ") but the CFD time step is " + std::to_string(dt)
          + " s; set 'every N' of fix couple/foam to deltaT / (DEM timestep)"
        );
    }
    lastDemTime_ = dem->time;
    ++exchanges_;
    return dem;
}


void Foam::idem::exchangeLink::beginWrite(const Time& runTime)
{
    try
    {
        channel_->beginWrite(ex::StepStamp{runTime.timeIndex(), runTime.value()}, 0);
    }
    catch (const std::exception& e)
    {
        abort(std::string("iDEM at CFD time ") + runTime.timeName() + ": " + e.what());
    }
}


void Foam::idem::exchangeLink::endWrite(const label written, const Time& runTime)
{
    try
    {
        channel_->endWrite(written);
    }
    catch (const std::exception& e)
    {
        abort(std::string("iDEM at CFD time ") + runTime.timeName() + ": " + e.what());
    }
}


void Foam::idem::exchangeLink::abort(const std::string& why)
{
    if (channel_)
    {
        try { channel_->fail(why); } catch (...) {}
        channel_.reset();    // removes the segment
    }
    FatalErrorInFunction << why.c_str() << exit(FatalError);
    std::abort();
}
