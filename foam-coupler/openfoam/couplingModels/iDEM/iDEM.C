/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

// The exchange and the core first: plain C++17, no OpenFOAM macro may touch them
#include "iDEM.H"
#include "idem/fluid/drag.h"

#include "fvc.H"
#include "addToRunTimeSelectionTable.H"
#include "IFstream.H"
#include "OFstream.H"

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
namespace fluid = ::idem::fluid;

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

Foam::idem::couplingModels::iDEM::forceTerms readForceTerms
(
    const Foam::dictionary& coeffs,
    const Foam::fvMesh& mesh
)
{
    Foam::idem::couplingModels::iDEM::forceTerms terms;
    terms.implicit = coeffs.lookupOrDefault<bool>("implicit", false);
    terms.projectedArea = areaKeyword(coeffs) == "projected";
    terms.pressureGradient = coeffs.lookupOrDefault<bool>("pressureGradientForce", true);
    terms.buoyancy = coeffs.lookupOrDefault<bool>("buoyancy", false);
    terms.g = Foam::Zero;
    terms.viscous = coeffs.lookupOrDefault<bool>("viscousForce", false);
    if (terms.buoyancy)
    {
        if (!coeffs.found("g"))
        {
            FatalIOErrorInFunction(coeffs)
                << "iDEM: 'buoyancy yes' needs the gravity vector, e.g. 'g (0 0 -9.81);'"
                << Foam::exit(Foam::FatalIOError);
        }
        terms.g = coeffs.get<Foam::vector>("g");
    }
    const Foam::IOdictionary& transport =
        mesh.lookupObject<Foam::IOdictionary>("transportProperties");
    terms.nu = Foam::dimensionedScalar("nu", Foam::dimViscosity, transport).value();
    return terms;
}

Foam::vector toVector(const ex::Vec3& v) { return Foam::vector(v.x, v.y, v.z); }
ex::Vec3 toVec3(const Foam::vector& v) { return ex::Vec3{v.x(), v.y(), v.z()}; }
Foam::vector toVector(const fluid::Vec3& v) { return Foam::vector(v.x(), v.y(), v.z()); }
fluid::Vec3 toEigen(const Foam::vector& v) { return fluid::Vec3(v.x(), v.y(), v.z()); }

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::idem::couplingModels::iDEM::iDEM
(
    const dictionary& dict,
    couplingFields& fields
)
:
    couplingModel(typeName, dict, fields),
    terms_(readForceTerms(coeffs_, fields.mesh)),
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
    link_(coeffs_, fields.mesh.time()),
    shapes_(coeffs_.lookupOrDefault<fileName>("shapes", "shapes.idem")),
    cells_(fields.mesh),
    report_(coeffs_, fields.mesh)
{
    readState();
    Info<< "iDEM coupling: transport " << link_.transportKeyword()
        << ", segment " << link_.address().c_str()
        << ", " << (terms_.implicit ? "semi-implicit" : "explicit") << " drag on the "
        << (terms_.projectedArea ? "projected area A'" : "equivalent sphere")
        << ", pressure-gradient force " << (terms_.pressureGradient ? "on" : "off")
        << ", buoyancy " << (terms_.buoyancy ? "on" : "off")
        << ", viscous force " << (terms_.viscous ? "on" : "off") << nl;

    link_.open
    (
        requiredFields(),
        [this](const ex::FieldSet& offered) { return offerProblem(offered); },
        boundBox(fields.mesh.points(), false)   // this processor's (mesh.bounds() is global)
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

ex::FieldSet Foam::idem::couplingModels::iDEM::requiredFields() const
{
    ex::FieldSet set
    {
        ex::Field::Position, ex::Field::Velocity, ex::Field::Volume,
        ex::Field::EquivalentDiameter, ex::Field::FluidForce
    };
    if (terms_.projectedArea)
    {
        set = set.with(ex::Field::Orientation).with(ex::Field::ShapeId);
    }
    if (terms_.implicit)
    {
        set = set.with(ex::Field::ExchangeCoefficient).with(ex::Field::FluidVelocity);
    }
    return set;
}


std::string Foam::idem::couplingModels::iDEM::offerProblem
(
    const ex::FieldSet& offered
) const
{
    const ex::FieldSet needed = requiredFields();
    const std::string segment = link_.address();
    for (int i = 0; i < ex::kFieldCount; ++i)
    {
        const auto f = static_cast<ex::Field>(i);
        if (needed.contains(f) && !offered.contains(f))
        {
            return
                "iDEM: segment " + segment + " carries " + offered.toString()
              + " but the chosen models need " + needed.toString()
              + " (missing " + ex::traits(f).name + "). Add it to 'fields' of fix"
                " couple/foam"
              + (f == ex::Field::ExchangeCoefficient || f == ex::Field::FluidVelocity
                 ? " (or use 'implicit yes' there)" : "")
              + (f == ex::Field::Orientation || f == ex::Field::ShapeId
                 ? ", or set 'area sphere' in iDEMCoeffs" : "")
              + ".";
        }
    }
    if (terms_.implicit != offered.contains(ex::Field::ExchangeCoefficient))
    {
        return
            std::string("iDEM: 'implicit ") + (terms_.implicit ? "yes" : "no")
          + "' in iDEMCoeffs but fix couple/foam uses 'implicit "
          + (terms_.implicit ? "no" : "yes") + "' (segment " + segment + " carries "
          + offered.toString() + "); both sides must agree.";
    }
    return std::string();
}


void Foam::idem::couplingModels::iDEM::zeroExchangeFields()
{
    fields_.Ksl.primitiveFieldRef() = 0;
    fields_.Us.primitiveFieldRef() = Zero;
    fields_.fExplicit.primitiveFieldRef() = Zero;
}


void Foam::idem::couplingModels::iDEM::endRun()
{
    zeroExchangeFields();
    const_cast<Time&>(fields_.mesh.time()).writeAndEnd();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::idem::couplingModels::iDEM::beforeFluidStep()
{
    if (!link_.live())
    {
        zeroExchangeFields();
        return;
    }
    const std::optional<ex::StepStamp> dem = link_.awaitDem(fields_.mesh.time());
    if (!dem)
    {
        endRun();
        return;
    }
    voidFractionModel::placement placed;
    const label outsideHere = placeParticles(*dem, placed);
    fluidStateAtParticles();
    const forceSums sums = particleForces(outsideHere);
    reactionOnFluid();
    report(*dem, placed, sums);
}


Foam::label Foam::idem::couplingModels::iDEM::placeParticles
(
    const ex::StepStamp& dem,
    voidFractionModel::placement& placed
)
{
    const label outside = placement_.place
    (
        link_.channel(), link_.exchanges(), cells_, voidFraction_(), link_, dem.step
    );

    // Void fraction (eqs. 1-2)
    volScalarField& n = fields_.voidfraction;
    placed = voidFraction_->setVoidfraction
    (
        placement_.volumes(), placement_.first(), placement_.weights(), n
    );
    if (link_.firstOfCoupledRun())
    {
        // The first DEM data are those of the start time: the particles were there at
        // t0 already, so the old time level gets the same n (else ddt(n) of eq. 1 would
        // see the whole bed appear within one step and push the fluid out of it). A
        // resumed run keeps the old level it read (the checkpoint's n): ddt(n) as in the
        // run checkpointed.
        n.oldTime().primitiveFieldRef() = n.primitiveField();
        n.oldTime().correctBoundaryConditions();
    }
    return outside;
}


void Foam::idem::couplingModels::iDEM::fluidStateAtParticles()
{
    // The fluid state at the start of the step
    const volVectorField& U = fields_.U;
    const volScalarField& n = fields_.voidfraction;
    tmp<volVectorField> gradp;
    if (terms_.pressureGradient) gradp = fvc::grad(fields_.p);
    tmp<volVectorField> lapU;
    if (terms_.viscous)
    {
        lapU = fvc::laplacian(dimensionedScalar("nu", dimViscosity, terms_.nu), U);
    }

    const DynamicList<label>& first = placement_.first();
    const DynamicList<cellWeight>& weights = placement_.weights();
    fluid_.setSize(placement_.tags().size());
    forAll(fluid_, i)
    {
        fluidAtParticle& f = fluid_[i];
        f.velocity = Zero;
        f.voidfraction = 0;
        f.pressureGradient = Zero;
        f.velocityLaplacian = Zero;
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            const label c = weights[k].cell;
            const scalar w = weights[k].weight;
            f.velocity += w*U[c];
            f.voidfraction += w*n[c];
            if (terms_.pressureGradient) f.pressureGradient += w*gradp()[c];
            if (terms_.viscous) f.velocityLaplacian += w*lapU()[c];
        }
    }
}


void Foam::idem::couplingModels::iDEM::readShapesIfNeeded()
{
    if (!terms_.projectedArea || !shapes_.empty()) return;
    ex::ExchangeChannel& channel = link_.channel();
    if (!channel.fields().contains(ex::Field::ShapeId)) return;
    const auto shape = channel.array<ex::Field::ShapeId>();
    for (const label tag : placement_.tags())
    {
        if (shape[tag] < 0) continue;
        try
        {
            shapes_.read(fields_.mesh.time().globalPath());
        }
        catch (const std::exception& e)
        {
            link_.abort
            (
                std::string("iDEM: 'area projected' and polyhedral particles need the shape"
                " templates: ") + e.what() + " (iDEMCoeffs 'shapes'; fix couple/foam writes"
                " it with 'shapes FILE')."
            );
        }
        return;
    }
}


Foam::scalar Foam::idem::couplingModels::iDEM::dragArea
(
    const label tag,
    const vector& slip,
    const scalar magSlip,
    const scalar d,
    const ex::ParticleArray<ex::Quat>& orientation,
    const ex::ParticleArray<std::int32_t>& shapeId
)
{
    if (!terms_.projectedArea || shapeId[tag] < 0) return fluid::sphereArea(d);
    const label s = shapeId[tag];
    if (s >= shapes_.size())
    {
        link_.abort("iDEM: particle " + std::to_string(tag) + " has shape template "
                    + std::to_string(s) + " but " + std::string(shapes_.file()) + " holds "
                    + std::to_string(shapes_.size()));
    }
    if (magSlip > VSMALL)
    {
        return shapes_.projectedArea(s, orientation[tag], slip/magSlip, d);
    }
    return shapes_.meanProjectedArea(s, d);  // no flow direction: S/4 (Cauchy)
}


Foam::idem::couplingModels::iDEM::forceSums
Foam::idem::couplingModels::iDEM::particleForces(const label outsideHere)
{
    readShapesIfNeeded();
    ex::ExchangeChannel& channel = link_.channel();
    const auto vel = channel.array<ex::Field::Velocity>();
    const auto deq = channel.array<ex::Field::EquivalentDiameter>();
    const scalar rho = fields_.rho.value();
    const scalar mu = rho*terms_.nu;
    const DynamicList<label>& tags = placement_.tags();

    link_.beginWrite(fields_.mesh.time());
    const answerArrays answer = answerArraysOf(channel);
    const auto& force = answer.force;
    const auto& coefficient = answer.coefficient;
    const auto& fluidVelocity = answer.fluidVelocity;
    ex::ParticleArray<ex::Quat> orientation;
    ex::ParticleArray<std::int32_t> shapeId;
    if (terms_.projectedArea)
    {
        orientation = channel.array<ex::Field::Orientation>();
        shapeId = channel.array<ex::Field::ShapeId>();
    }

    forceSums sums{Zero, Zero, 0};
    forces_.setSize(tags.size());
    forAll(tags, i)
    {
        const label tag = tags[i];
        const scalar Vp = placement_.volumes()[i];
        const scalar d = deq[tag];
        const fluidAtParticle& f = fluid_[i];
        particleForce& p = forces_[i];
        p.velocity = toVector(vel[tag]);

        // eq. 17: F_D = 1/2 A C_D rho |w| w = K w
        const vector slip = f.velocity - p.velocity;
        const scalar magSlip = mag(slip);
        const scalar Re = fluid::reynoldsNumber(rho, d, magSlip, mu);
        const scalar A = dragArea(tag, slip, magSlip, d, orientation, shapeId);
        p.K = fluid::exchangeCoefficient(A, mu, drag_->CdRe(Re, f.voidfraction), d);
        p.drag = toVector(fluid::dragForce(p.K, toEigen(slip)));

        // eq. 20 and the optional terms (p is kinematic)
        p.other = Zero;
        if (terms_.pressureGradient)
        {
            p.other += toVector
            (
                fluid::pressureGradientForce(Vp, rho, toEigen(f.pressureGradient))
            );
        }
        if (terms_.buoyancy)
        {
            p.other += toVector(fluid::buoyancyForce(Vp, rho, toEigen(terms_.g)));
        }
        if (terms_.viscous)
        {
            p.other += toVector
            (
                fluid::viscousForce(Vp, rho, terms_.nu, toEigen(f.velocityLaplacian))
            );
        }

        sums.drag += p.drag;
        sums.force += p.drag + p.other;   // eq. 16
        if (terms_.implicit)
        {
            force[tag] = toVec3(p.other);
            coefficient[tag] = p.K;
            fluidVelocity[tag] = toVec3(f.velocity);
        }
        else
        {
            force[tag] = toVec3(p.drag + p.other);
        }
    }
    sums.outside = zeroParticlesOutside(outsideHere);
    link_.endWrite(tags.size(), fields_.mesh.time());
    report_.warnOutside(sums.outside, fields_.mesh.time().timeName());
    return sums;
}


Foam::idem::couplingModels::iDEM::answerArrays
Foam::idem::couplingModels::iDEM::answerArraysOf(ex::ExchangeChannel& channel) const
{
    answerArrays answer;
    answer.force = channel.array<ex::Field::FluidForce>();
    if (terms_.implicit)
    {
        answer.coefficient = channel.array<ex::Field::ExchangeCoefficient>();
        answer.fluidVelocity = channel.array<ex::Field::FluidVelocity>();
    }
    return answer;
}


Foam::label Foam::idem::couplingModels::iDEM::zeroParticlesOutside(const label outsideHere)
{
    ex::ExchangeChannel& channel = link_.channel();
    auto presence = channel.presence();
    const label capacity = channel.capacity();
    const answerArrays answer = answerArraysOf(channel);
    const auto& force = answer.force;
    const auto& coefficient = answer.coefficient;
    const auto& fluidVelocity = answer.fluidVelocity;
    auto zero = [&](const label tag)
    {
        force[tag] = ex::Vec3{};
        if (terms_.implicit) { coefficient[tag] = 0; fluidVelocity[tag] = ex::Vec3{}; }
    };

    if (!Pstream::parRun())
    {
        if (outsideHere > 0)
        {
            for (label tag = 1; tag <= capacity; ++tag)
            {
                if (presence.contains(tag) && placement_.cellOf(tag) < 0) zero(tag);
            }
        }
        return outsideHere;
    }
    label local = placement_.tags().size();
    reduce(local, sumOp<label>());
    const label outsideAll = max(label(channel.particleCount()) - local, label(0));
    if (outsideAll > 0)
    {
        // rare (only when particles left the mesh): which tags has anybody?
        labelList mine(capacity, 0);
        for (const label tag : placement_.tags()) mine[tag - 1] = 1;
        Pstream::listCombineGather(mine, maxEqOp<label>());
        Pstream::listCombineScatter(mine);
        if (Pstream::master())
        {
            for (label tag = 1; tag <= capacity; ++tag)
            {
                if (presence.contains(tag) && !mine[tag - 1]) zero(tag);
            }
        }
    }
    return outsideAll;
}


void Foam::idem::couplingModels::iDEM::reactionOnFluid()
{
    const scalarField& V = fields_.mesh.V();
    scalarField& Ksl = fields_.Ksl.primitiveFieldRef();
    vectorField& Us = fields_.Us.primitiveFieldRef();
    vectorField& fE = fields_.fExplicit.primitiveFieldRef();
    Ksl = 0;
    Us = Zero;          // holds sum K v / V until the division below
    fE = Zero;
    if (!terms_.implicit)
    {
        betaExplicit_.setSize(fields_.mesh.nCells());
        betaExplicit_ = 0;
    }

    const DynamicList<label>& first = placement_.first();
    const DynamicList<cellWeight>& weights = placement_.weights();
    forAll(forces_, i)
    {
        const particleForce& p = forces_[i];
        for (label k = first[i]; k < first[i + 1]; ++k)
        {
            const label c = weights[k].cell;
            const scalar w = weights[k].weight;
            if (terms_.implicit)
            {
                Ksl[c] += w*p.K/V[c];
                Us[c] += (w*p.K/V[c])*p.velocity;
            }
            else
            {
                fE[c] -= (w/V[c])*p.drag;
                betaExplicit_[c] += w*p.K/V[c];
            }
        }
    }
    forAll(Ksl, c)
    {
        Us[c] = Ksl[c] > 0 ? Us[c]/Ksl[c] : vector(Zero);
    }
    fields_.Ksl.correctBoundaryConditions();
    fields_.Us.correctBoundaryConditions();
    fields_.fExplicit.correctBoundaryConditions();
}


void Foam::idem::couplingModels::iDEM::report
(
    const ex::StepStamp& dem,
    const voidFractionModel::placement& placed,
    const forceSums& sums
)
{
    const fvMesh& mesh = fields_.mesh;
    const Time& runTime = mesh.time();
    const volScalarField& n = fields_.voidfraction;
    const scalarField& V = mesh.V();
    const scalarField& Ksl = fields_.Ksl.primitiveField();

    // Volume and momentum balances (what the tests check)
    couplingReport::balances b;
    b.time = runTime.value();
    b.demStep = dem.step;
    b.particles = placement_.tags().size();
    b.outside = sums.outside;
    b.particleVolume = sum(placement_.volumes());
    b.solidVolume = gSum((1 - n.primitiveField())*V);
    b.fluidSource = gSum
    (
        V*(Ksl*(fields_.Us.primitiveField() - fields_.U.primitiveField())
      + fields_.fExplicit.primitiveField())
    );
    b.lostVolume = placed.lost;
    b.drag = sums.drag;
    b.force = sums.force;
    reduce(b.particleVolume, sumOp<scalar>());
    reduce(b.lostVolume, sumOp<scalar>());
    reduce(b.particles, sumOp<label>());
    reduce(b.drag, sumOp<vector>());
    reduce(b.force, sumOp<vector>());
    b.minVoidfraction = gMin(n.primitiveField());

    if (!terms_.implicit)
    {
        const scalar rho = fields_.rho.value();
        const scalar dt = runTime.deltaTValue();
        report_.checkExplicitDrag
        (
            gMax(dt*betaExplicit_/(rho*n.primitiveField())),
            voidFraction_->minimum(),
            runTime.timeName()
        );
    }
    report_.summarise(b);

    label spread = placed.spreadCells, clamped = placed.clampedCells;
    reduce(spread, sumOp<label>());
    reduce(clamped, sumOp<label>());
    report_.warnPlacement
    (
        spread,
        clamped,
        returnReduce(mesh.nCells(), sumOp<label>()),
        b.lostVolume,
        voidFraction_(),
        runTime.timeName()
    );
    report_.record(b);
}


// A checkpoint's cell hints (writeState): labels, exact in ascii
void Foam::idem::couplingModels::iDEM::writeState(const fileName& timeDir) const
{
    OFstream os(timeDir/"uniform"/"iDEMcellHints");
    os  << labelList(placement_.cellHints().begin(), placement_.cellHints().end()) << nl;
}


void Foam::idem::couplingModels::iDEM::readState()
{
    const fileName file(fields_.mesh.time().timePath()/"uniform"/"iDEMcellHints");
    if (!isFile(file)) return;
    IFstream is(file);
    const labelList hints(is);
    placement_.setCellHints(std::vector<label>(hints.begin(), hints.end()));
    Info<< "iDEM: cell hints of " << hints.size() << " tags from " << file << nl << endl;
}
