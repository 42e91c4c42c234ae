/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

// The exchange first: plain C++17, no OpenFOAM macro may touch it
#include "idem/exchange/shared_memory_channel.h"

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "iDEM.H"
#include "fvc.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace idem
{
namespace couplingModels
{
    defineTypeNameAndDebug(iDEM, 0);
    addToRunTimeSelectionTable(couplingModel, iDEM, dictionary);
}
}
}

namespace ex = ::idem::exchange;

namespace
{

Foam::word areaKeyword(const Foam::dictionary& coeffs)
{
    const Foam::word area(coeffs.lookupOrDefault<Foam::word>("area", "projected"));
    if (area != "projected" && area != "sphere")
    {
        FatalIOErrorInFunction(coeffs)
            << "iDEM: 'area " << area << "' is not known; valid: projected (A' of eq. 17)"
            << " or sphere (pi d^2/4 of the equivalent sphere)" << Foam::exit(Foam::FatalIOError);
    }
    return area;
}

const Foam::dictionary& subModelDict(const Foam::dictionary& coeffs, const char* name,
                                     const char* valid)
{
    if (!coeffs.isDict(name))
    {
        FatalIOErrorInFunction(coeffs)
            << "iDEM: sub-dictionary '" << name << " { type ...; }' is missing in iDEMCoeffs;"
            << " valid types: " << valid << Foam::exit(Foam::FatalIOError);
    }
    return coeffs.subDict(name);
}

Foam::vector toVector(const ex::Vec3& v) { return Foam::vector(v.x, v.y, v.z); }
ex::Vec3 toVec3(const Foam::vector& v) { return ex::Vec3{v.x(), v.y(), v.z()}; }

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::idem::couplingModels::iDEM::iDEM
(
    const dictionary& dict,
    couplingFields& fields
)
:
    couplingModel(typeName, dict, fields),
    segment_(coeffs_.lookupOrDefault<word>("segment", word::null)),
    implicit_(coeffs_.lookupOrDefault<bool>("implicit", false)),
    projectedArea_(areaKeyword(coeffs_) == "projected"),
    pressureGradient_(coeffs_.lookupOrDefault<bool>("pressureGradientForce", true)),
    buoyancy_(coeffs_.lookupOrDefault<bool>("buoyancy", false)),
    g_(Zero),
    viscous_(coeffs_.lookupOrDefault<bool>("viscousForce", false)),
    stallTimeout_(coeffs_.lookupOrDefault<scalar>("stallTimeout", 10)),
    attachTimeout_(coeffs_.lookupOrDefault<scalar>("attachTimeout", 60)),
    voidFraction_
    (
        voidFractionModel::New
        (
            subModelDict(coeffs_, "voidFractionModel", "centre divided"),
            fields.mesh
        )
    ),
    drag_
    (
        dragModel::New
        (
            subModelDict(coeffs_, "dragModel", "Ergun WenYu DiFelice HuilinGidaspow")
        )
    ),
    nu_(0),
    shapesFile_(coeffs_.lookupOrDefault<fileName>("shapes", "shapes.idem")),
    cells_(fields.mesh),
    finished_(false),
    exchanges_(0),
    lastDemTime_(0),
    outsideWarned_(0),
    spreadReported_(0),
    clampedReported_(0),
    placementWarnings_(0),
    explicitWarnings_(0)
{
    if (buoyancy_)
    {
        if (!coeffs_.found("g"))
        {
            FatalIOErrorInFunction(coeffs_)
                << "iDEM: 'buoyancy yes' needs the gravity vector, e.g. 'g (0 0 -9.81);'"
                << exit(FatalIOError);
        }
        g_ = coeffs_.get<vector>("g");
    }
    if (!(stallTimeout_ > 0) || !(attachTimeout_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "iDEM: stallTimeout and attachTimeout must be > 0 s; got "
            << stallTimeout_ << " and " << attachTimeout_ << exit(FatalIOError);
    }

    const IOdictionary& transport =
        fields.mesh.lookupObject<IOdictionary>("transportProperties");
    nu_ = dimensionedScalar("nu", dimViscosity, transport).value();

    if (segment_.empty())
    {
        const Time& t = fields.mesh.time();
        const fileName casePath = t.rootPath()/t.globalCaseName();
        segment_ = ex::segmentNameFor(casePath);
    }

    Info<< "iDEM coupling: segment " << segment_
        << ", " << (implicit_ ? "semi-implicit" : "explicit") << " drag on the "
        << (projectedArea_ ? "projected area A'" : "equivalent sphere")
        << ", pressure-gradient force " << (pressureGradient_ ? "on" : "off")
        << ", buoyancy " << (buoyancy_ ? "on" : "off")
        << ", viscous force " << (viscous_ ? "on" : "off") << nl;

    if (coeffs_.lookupOrDefault<bool>("log", true) && Pstream::master())
    {
        const fileName dir = fields.mesh.time().globalPath()/"postProcessing"/"iDEM";
        mkDir(dir);
        log_.reset(new OFstream(dir/"coupling.csv"));
        log_()
            << "time,demStep,particles,outside,particleVolume,solidVolume,lostVolume,"
            << "minVoidfraction,dragX,dragY,dragZ,fluidSourceX,fluidSourceY,fluidSourceZ,"
            << "forceX,forceY,forceZ" << endl;
        log_().precision(12);
    }

    openChannel();
}


Foam::idem::couplingModels::iDEM::~iDEM()
{
    if (channel_ && !finished_)
    {
        try { channel_->finish(); } catch (...) {}
    }
    channel_.reset();
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

ex::FieldSet Foam::idem::couplingModels::iDEM::requiredFields() const
{
    ex::FieldSet set
    {
        ex::Field::Position, ex::Field::Velocity, ex::Field::Volume,
        ex::Field::EquivalentDiameter, ex::Field::FluidForce
    };
    if (projectedArea_)
    {
        set = set.with(ex::Field::Orientation).with(ex::Field::ShapeId);
    }
    if (implicit_)
    {
        set = set.with(ex::Field::ExchangeCoefficient).with(ex::Field::FluidVelocity);
    }
    return set;
}


void Foam::idem::couplingModels::iDEM::openChannel()
{
    const ex::FieldSet needed = requiredFields();
    Info<< "iDEM: waiting up to " << attachTimeout_ << " s for the DEM side to create "
        << segment_ << " (fields needed: " << needed.toString().c_str() << ")" << nl << endl;

    const auto deadline = std::chrono::steady_clock::now()
      + std::chrono::milliseconds(label(1000*attachTimeout_));
    std::optional<ex::FieldSet> offered;
    while (!(offered = ex::offeredFields(segment_)))
    {
        if (ex::launcherPeerExited())
        {
            FatalErrorInFunction
                << "iDEM: the DEM side (pid " << ex::launcherPeerPid() << ", IDEM_PEER_PID)"
                << " exited before creating the exchange segment " << segment_
                << "; see its log." << exit(FatalError);
        }
        if (std::chrono::steady_clock::now() > deadline)
        {
            FatalErrorInFunction
                << "iDEM: the DEM side did not create the exchange segment " << segment_
                << " within attachTimeout " << attachTimeout_ << " s. Start liggghts-idem with"
                << " 'fix ... couple/foam segment " << segment_ << " ...' (idem-run does it)."
                << exit(FatalError);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    // A mismatch is told to the DEM side through the segment (rejectSegment), so that it
    // stops at once with this reason instead of waiting out its attach timeout.
    const ex::Participant who{ex::Side::Cfd, Pstream::myProcNo(), Pstream::nProcs()};
    auto mismatch = [&](const std::string& why)
    {
        ex::rejectSegment(segment_, who, "idemFoam (CFD) rejected the layout: " + why);
        FatalErrorInFunction << why.c_str() << exit(FatalError);
    };
    for (int i = 0; i < ex::kFieldCount; ++i)
    {
        const auto f = static_cast<ex::Field>(i);
        if (needed.contains(f) && !offered->contains(f))
        {
            mismatch
            (
                "iDEM: segment " + std::string(segment_) + " carries "
              + offered->toString() + " but the chosen models need " + needed.toString()
              + " (missing " + ex::traits(f).name + "). Add it to 'fields' of fix"
                " couple/foam"
              + (f == ex::Field::ExchangeCoefficient || f == ex::Field::FluidVelocity
                 ? " (or use 'implicit yes' there)" : "")
              + (f == ex::Field::Orientation || f == ex::Field::ShapeId
                 ? ", or set 'area sphere' in iDEMCoeffs" : "")
              + "."
            );
        }
    }
    if (implicit_ != offered->contains(ex::Field::ExchangeCoefficient))
    {
        mismatch
        (
            std::string("iDEM: 'implicit ") + (implicit_ ? "yes" : "no") + "' in iDEMCoeffs but"
            " fix couple/foam uses 'implicit " + (implicit_ ? "no" : "yes") + "' (segment "
          + std::string(segment_) + " carries " + offered->toString()
          + "); both sides must agree."
        );
    }

    ex::ChannelOptions options;
    options.stallTimeout = std::chrono::milliseconds(label(1000*stallTimeout_));
    options.attachTimeout = std::chrono::milliseconds(label(1000*attachTimeout_));
    try
    {
        channel_ = ex::SharedMemoryChannel::open
        (
            segment_,
            who,
            *offered,
            options
        );
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction
            << "iDEM: cannot open the exchange segment: " << e.what() << exit(FatalError);
    }
    Info<< "iDEM: attached to " << segment_ << " carrying "
        << channel_->fields().toString().c_str() << nl << endl;
}


void Foam::idem::couplingModels::iDEM::readShapes()
{
    fileName path = shapesFile_;
    path.expand();
    if (!path.isAbsolute())
    {
        path = fields_.mesh.time().globalPath()/path;
    }
    std::ifstream in(path.c_str());
    std::string magic;
    int version = 0;
    label count = -1;
    std::string word1;
    if (!(in >> magic >> version) || magic != "iDEM-shapes" || version != 1
        || !(in >> word1 >> count) || word1 != "templates" || count < 0)
    {
        abort
        (
            "iDEM: 'area projected' and polyhedral particles need the shape templates; "
            "cannot read an 'iDEM-shapes 1' file at " + std::string(path)
          + " (iDEMCoeffs 'shapes'; fix couple/foam writes it with 'shapes FILE')."
        );
    }
    shapeFaces_.assign(count, {});
    for (label t = 0; t < count; ++t)
    {
        std::string key, name;
        label index = -1, faces = -1;
        if (!(in >> key >> index >> name >> faces) || key != "template" || index != t
            || faces < 4)
        {
            abort("iDEM: malformed template " + std::to_string(t) + " in " + std::string(path));
        }
        for (label f = 0; f < faces; ++f)
        {
            scalar x, y, z;
            if (!(in >> x >> y >> z))
            {
                abort("iDEM: truncated template " + std::to_string(t) + " in "
                      + std::string(path));
            }
            shapeFaces_[t].push_back(vector(x, y, z));
        }
    }
    Info<< "iDEM: " << count << " shape templates from " << path << endl;
}


Foam::scalar Foam::idem::couplingModels::iDEM::projectedArea
(
    label shape,
    const vector& qv,
    scalar qw,
    const vector& dir,
    scalar d
) const
{
    // direction in the body frame: rotate by the conjugate quaternion
    const vector t = 2*((-qv) ^ dir);
    const vector body = dir + qw*t + ((-qv) ^ t);
    // A(d) = 1/2 sum_f |a_f . d| for the face area vectors a_f of a convex body
    scalar A = 0;
    for (const vector& a : shapeFaces_[shape])
    {
        A += mag(a & body);
    }
    return 0.5*A*d*d;
}


void Foam::idem::couplingModels::iDEM::abort(const std::string& why)
{
    if (channel_)
    {
        try { channel_->fail(why); } catch (...) {}
        channel_.reset();    // removes the segment
    }
    FatalErrorInFunction << why.c_str() << exit(FatalError);
    ::abort();
}


void Foam::idem::couplingModels::iDEM::zeroExchangeFields()
{
    fields_.Ksl.primitiveFieldRef() = 0;
    fields_.Us.primitiveFieldRef() = Zero;
    fields_.fExplicit.primitiveFieldRef() = Zero;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::idem::couplingModels::iDEM::beforeFluidStep()
{
    const fvMesh& mesh = fields_.mesh;
    const Time& runTime = mesh.time();
    if (finished_ || !channel_)
    {
        zeroExchangeFields();
        return;
    }

    // 1. The DEM side's particles of this step (bounded wait)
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
        zeroExchangeFields();
        const_cast<Time&>(runTime).writeAndEnd();
        return;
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

    // 2. This processor's particles, read in place
    auto presence = channel_->presence();
    const auto pos = channel_->array<ex::Field::Position>();
    const auto vel = channel_->array<ex::Field::Velocity>();
    const auto vol = channel_->array<ex::Field::Volume>();
    const auto deq = channel_->array<ex::Field::EquivalentDiameter>();
    const bool haveShapes = channel_->fields().contains(ex::Field::ShapeId);
    const label capacity = channel_->capacity();
    if (label(cellHint_.size()) < capacity) cellHint_.resize(capacity, -1);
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
        const point x = toVector(pos[tag]);
        label& hint = cellHint_[tag - 1];
        lastPlacement& last = placed_[tag - 1];
        const bool still =
            hint >= 0 && last.exchange == exchanges_ - 1 && last.count > 0
         && pos[tag].x == last.position.x && pos[tag].y == last.position.y
         && pos[tag].z == last.position.z && deq[tag] == last.diameter;
        const label cell = still ? hint : cells_.findCell(x, hint);
        hint = cell;
        if (cell < 0)
        {
            ++outside;
            continue;
        }
        if (!(vol[tag] > 0) || !(deq[tag] > 0))
        {
            abort
            (
                "iDEM: particle " + std::to_string(tag) + " has volume "
              + std::to_string(vol[tag]) + " and equivalent diameter "
              + std::to_string(deq[tag]) + " (DEM step " + std::to_string(dem->step)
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
            voidFraction_->shares(x, deq[tag], cell, cells_, weights_);
        }
        last.exchange = exchanges_;
        last.position = pos[tag];
        last.diameter = deq[tag];
        last.start = nextPlacedShares_.size();
        last.count = weights_.size() - from;
        for (label k = from; k < weights_.size(); ++k) nextPlacedShares_.append(weights_[k]);
    }
    first_.append(weights_.size());
    placedShares_.swap(nextPlacedShares_);  // keeps both capacities

    // 3. Void fraction (eqs. 1-2)
    volScalarField& n = fields_.voidfraction;
    const voidFractionModel::placement placed =
        voidFraction_->setVoidfraction(volumes_, first_, weights_, n);
    const scalar lost = placed.lost;
    if (exchanges_ == 1)
    {
        // The first DEM data are those of the start time: the particles were there at
        // t0 already, so the old time level gets the same n (else ddt(n) of eq. 1 would
        // see the whole bed appear within one step and push the fluid out of it).
        n.oldTime().primitiveFieldRef() = n.primitiveField();
        n.oldTime().correctBoundaryConditions();
    }

    // 4. Forces from the fluid state at the start of the step
    const volVectorField& U = fields_.U;
    const scalar rho = fields_.rho.value();
    const scalar mu = rho*nu_;
    const scalarField& V = mesh.V();
    tmp<volVectorField> gradp;
    if (pressureGradient_) gradp = fvc::grad(fields_.p);
    tmp<volVectorField> lapU;
    if (viscous_) lapU = fvc::laplacian(dimensionedScalar("nu", dimViscosity, nu_), U);

    if (projectedArea_ && haveShapes && shapeFaces_.empty())
    {
        const auto shape = channel_->array<ex::Field::ShapeId>();
        for (const label tag : tags_)
        {
            if (shape[tag] >= 0) { readShapes(); break; }
        }
    }

    scalarField& Ksl = fields_.Ksl.primitiveFieldRef();
    vectorField& Us = fields_.Us.primitiveFieldRef();
    vectorField& fE = fields_.fExplicit.primitiveFieldRef();
    Ksl = 0;
    Us = Zero;          // holds sum K v / V until the division below
    fE = Zero;

    vector sumDrag(Zero), sumForce(Zero);
    // explicit drag: the exchange coefficient per cell, sum w K / V_c (stability check below)
    scalarField betaExplicit;
    if (!implicit_) betaExplicit.setSize(mesh.nCells(), Zero);
    try
    {
        channel_->beginWrite(ex::StepStamp{runTime.timeIndex(), runTime.value()}, 0);
    }
    catch (const std::exception& e)
    {
        abort(std::string("iDEM at CFD time ") + runTime.timeName() + ": " + e.what());
    }
    const auto force = channel_->array<ex::Field::FluidForce>();
    ex::ParticleArray<double> coefficient;
    ex::ParticleArray<ex::Vec3> fluidVelocity;
    if (implicit_)
    {
        coefficient = channel_->array<ex::Field::ExchangeCoefficient>();
        fluidVelocity = channel_->array<ex::Field::FluidVelocity>();
    }
    ex::ParticleArray<ex::Quat> orientation;
    ex::ParticleArray<std::int32_t> shapeId;
    if (projectedArea_)
    {
        orientation = channel_->array<ex::Field::Orientation>();
        shapeId = channel_->array<ex::Field::ShapeId>();
    }
    constexpr scalar pi = constant::mathematical::pi;

    forAll(tags_, i)
    {
        const label tag = tags_[i];
        const scalar Vp = volumes_[i];
        const scalar d = deq[tag];
        const vector v = toVector(vel[tag]);

        // fluid state at the particle: the void-fraction shares as weights
        vector uf(Zero), gp(Zero), lap(Zero);
        scalar nf = 0;
        for (label k = first_[i]; k < first_[i + 1]; ++k)
        {
            const label c = weights_[k].cell;
            const scalar w = weights_[k].weight;
            uf += w*U[c];
            nf += w*n[c];
            if (pressureGradient_) gp += w*gradp()[c];
            if (viscous_) lap += w*lapU()[c];
        }

        // eq. 17: F_D = 1/2 A C_D rho |w| w = K w, K = 1/2 A mu (C_D Re)/d
        const vector slip = uf - v;
        const scalar magSlip = mag(slip);
        const scalar Re = rho*d*magSlip/mu;
        scalar A = 0.25*pi*d*d;
        if (projectedArea_ && shapeId[tag] >= 0)
        {
            const label s = shapeId[tag];
            if (s >= label(shapeFaces_.size()))
            {
                abort("iDEM: particle " + std::to_string(tag) + " has shape template "
                      + std::to_string(s) + " but " + std::string(shapesFile_) + " holds "
                      + std::to_string(shapeFaces_.size()));
            }
            const ex::Quat q = orientation[tag];
            if (magSlip > VSMALL)
            {
                A = projectedArea(s, vector(q.x, q.y, q.z), q.w, slip/magSlip, d);
            }
            else
            {
                // no flow direction: the orientation average S/4 (Cauchy)
                scalar S = 0;
                for (const vector& a : shapeFaces_[s]) S += mag(a);
                A = 0.25*S*d*d;
            }
        }
        const scalar K = 0.5*A*mu*drag_->CdRe(Re, nf)/d;
        const vector Fd = K*slip;

        // eq. 20 and the optional terms (p is kinematic: times rho)
        vector Fother(Zero);
        if (pressureGradient_) Fother -= Vp*rho*gp;
        if (buoyancy_) Fother -= Vp*rho*g_;
        if (viscous_) Fother += Vp*rho*nu_*lap;

        sumDrag += Fd;
        sumForce += Fd + Fother;

        // 5. the reaction on the fluid, cell by cell with the same shares
        if (implicit_)
        {
            force[tag] = toVec3(Fother);
            coefficient[tag] = K;
            fluidVelocity[tag] = toVec3(uf);
            for (label k = first_[i]; k < first_[i + 1]; ++k)
            {
                const label c = weights_[k].cell;
                const scalar w = weights_[k].weight;
                Ksl[c] += w*K/V[c];
                Us[c] += (w*K/V[c])*v;
            }
        }
        else
        {
            force[tag] = toVec3(Fd + Fother);
            for (label k = first_[i]; k < first_[i + 1]; ++k)
            {
                const label c = weights_[k].cell;
                fE[c] -= (weights_[k].weight/V[c])*Fd;
                betaExplicit[c] += weights_[k].weight*K/V[c];
            }
        }
    }

    // Particles outside every processor's cells get no force (written as zero)
    label outsideAll = outside;
    if (Pstream::parRun())
    {
        label local = tags_.size();
        reduce(local, sumOp<label>());
        outsideAll = max(label(channel_->particleCount()) - local, label(0));
        if (outsideAll > 0)
        {
            // rare (only when particles left the mesh): which tags has anybody?
            labelList mine(capacity, 0);
            for (const label tag : tags_) mine[tag - 1] = 1;
            Pstream::listCombineGather(mine, maxEqOp<label>());
            Pstream::listCombineScatter(mine);
            if (Pstream::master())
            {
                for (label tag = 1; tag <= capacity; ++tag)
                {
                    if (presence.contains(tag) && !mine[tag - 1])
                    {
                        force[tag] = ex::Vec3{};
                        if (implicit_) { coefficient[tag] = 0; fluidVelocity[tag] = ex::Vec3{}; }
                    }
                }
            }
        }
    }
    else if (outside > 0)
    {
        for (label tag = 1; tag <= capacity; ++tag)
        {
            if (presence.contains(tag) && cellHint_[tag - 1] < 0)
            {
                force[tag] = ex::Vec3{};
                if (implicit_) { coefficient[tag] = 0; fluidVelocity[tag] = ex::Vec3{}; }
            }
        }
    }
    try
    {
        channel_->endWrite(tags_.size());
    }
    catch (const std::exception& e)
    {
        abort(std::string("iDEM at CFD time ") + runTime.timeName() + ": " + e.what());
    }
    if (outsideAll > 0 && outsideWarned_ < 5)
    {
        ++outsideWarned_;
        WarningInFunction
            << "iDEM: " << outsideAll << " particles lie outside the fluid mesh at time "
            << runTime.timeName() << "; they get no fluid force" << endl;
    }

    forAll(Ksl, c)
    {
        Us[c] = Ksl[c] > 0 ? Us[c]/Ksl[c] : vector(Zero);
    }
    fields_.Ksl.correctBoundaryConditions();
    fields_.Us.correctBoundaryConditions();
    fields_.fExplicit.correctBoundaryConditions();

    // Diagnostics: volume and momentum balances (what the tests check)
    scalar particleVolume = sum(volumes_);
    scalar solidVolume = gSum((1 - n.primitiveField())*V);
    vector fluidSource = gSum(V*(Ksl*(Us - U.primitiveField()) + fE));
    scalar lostAll = lost;
    label particles = tags_.size();
    reduce(particleVolume, sumOp<scalar>());
    reduce(lostAll, sumOp<scalar>());
    reduce(particles, sumOp<label>());
    reduce(sumDrag, sumOp<vector>());
    reduce(sumForce, sumOp<vector>());
    const scalar nMin = gMin(n.primitiveField());

    // Explicit drag relaxes the fluid velocity by the factor 1 - dt Ksl/(rho n) per step; past
    // 2 it grows without bound (a floating-point exception some steps later): say so first.
    if (!implicit_ && explicitWarnings_ < 3)
    {
        const scalar rMax = gMax(dt*betaExplicit/(rho*n.primitiveField()));
        if (rMax > 2)
        {
            ++explicitWarnings_;
            WarningInFunction
                << "iDEM at time " << runTime.timeName() << ": explicit drag is unstable:"
                << " dt Ksl/(rho n) reaches " << rMax << " (> 2) in a cell"
                << " (n there >= voidFractionModel 'minimum' " << voidFraction_->minimum()
                << "). Use 'implicit yes' (iDEMCoeffs and fix couple/foam), a smaller"
                << " deltaT or a larger 'minimum'." << endl;
        }
    }

    Info<< "iDEM: DEM step " << dem->step << ", " << particles << " particles";
    if (outsideAll) Info<< " (+" << outsideAll << " outside)";
    Info<< ", solid volume " << solidVolume << " of " << particleVolume
        << ", min n " << nMin << ", drag sum " << sumDrag
        << ", fluid source " << fluidSource << nl;
    label spreadAll = placed.spreadCells, clampedAll = placed.clampedCells;
    reduce(spreadAll, sumOp<label>());
    reduce(clampedAll, sumOp<label>());
    if
    (
        (spreadAll != spreadReported_ || clampedAll != clampedReported_)
     && placementWarnings_ < 10
    )
    {
        // told when it starts and whenever the counts change (at most 10 times; the unplaced
        // volume of every step is in coupling.csv, column lostVolume)
        ++placementWarnings_;
        spreadReported_ = spreadAll;
        clampedReported_ = clampedAll;
        if (spreadAll > 0)
        {
            WarningInFunction
                << "iDEM at time " << runTime.timeName() << ": " << spreadAll << " of "
                << returnReduce(mesh.nCells(), sumOp<label>()) << " cells held more"
                << " particle volume than (1 - minimum) of the cell (voidFractionModel"
                << " 'minimum' " << voidFraction_->minimum() << "); "
                << (voidFraction_->redistributionSweeps() > 0
                    ? "the excess and those particles' force shares were moved to cells with"
                      " room within 'redistributionSweeps' "
                      + std::to_string(voidFraction_->redistributionSweeps())
                      + " face-neighbour layers. "
                    : std::string("'redistributionSweeps 0': the excess is not moved. ")).c_str()
                << clampedAll << " cells were clamped to n = minimum with volume left over."
                << (placementWarnings_ == 10 ? " (last such message)" : "") << endl;
        }
    }
    if (lostAll > 0)
    {
        Info<< "iDEM: warning: " << lostAll << " m^3 of particle volume could not be placed"
            << " under the void-fraction minimum " << voidFraction_->minimum()
            << " (" << clampedAll << " cells clamped; no room within 'redistributionSweeps' "
            << voidFraction_->redistributionSweeps() << " layers)" << nl;
    }
    if (log_.valid())
    {
        log_()
            << runTime.value() << ',' << dem->step << ',' << particles << ',' << outsideAll
            << ',' << particleVolume << ',' << solidVolume << ',' << lostAll << ',' << nMin
            << ',' << sumDrag.x() << ',' << sumDrag.y() << ',' << sumDrag.z()
            << ',' << fluidSource.x() << ',' << fluidSource.y() << ',' << fluidSource.z()
            << ',' << sumForce.x() << ',' << sumForce.y() << ',' << sumForce.z() << endl;
    }
}
