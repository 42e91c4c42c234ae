/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

// The exchange first: plain C++17, no OpenFOAM macro may touch it
#include "idem/exchange/checkpoint.h"

#include "checkpointWriter.H"

#include "OFstream.H"
#include "Pstream.H"
#include "Time.H"

#include <cstdio>
#include <string>

namespace ex = ::idem::exchange;

namespace
{

std::string exact(const Foam::scalar v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

ex::CheckpointPlan planOf(const Foam::label every, const Foam::fileName& dir)
{
    ex::CheckpointPlan plan;
    plan.every = every;
    plan.dir = dir;
    return plan;
}

//- Every rank's verdict, so that all ranks stop together on a failed write
void agree(bool ok, const std::string& what)
{
    Foam::reduce(ok, Foam::andOp<bool>());
    if (!ok)
    {
        FatalErrorInFunction
            << "iDEM checkpoint: " << what.c_str() << Foam::exit(Foam::FatalError);
    }
}

} // namespace


Foam::idem::checkpointWriter::checkpointWriter(const fvMesh& mesh)
:
    mesh_(mesh),
    every_(0)
{
    try
    {
        const ex::CheckpointPlan plan = ex::checkpointPlanFromEnvironment();
        every_ = plan.every;
        dir_ = plan.dir;
    }
    catch (const ex::ExchangeError& e)
    {
        FatalErrorInFunction << "iDEM: " << e.what() << exit(FatalError);
    }
    if (every_ > 0)
    {
        Info<< "iDEM: a checkpoint every " << every_ << " time steps in " << dir_
            << nl << endl;
    }
}


void Foam::idem::checkpointWriter::writeFields(const fileName& timeDir) const
{
    const Time& runTime = mesh_.time();
    mkDir(timeDir/"uniform");
    const objectRegistry& registry = mesh_;
    for (const word& name : registry.sortedToc())
    {
        const regIOobject* obj = registry.cfindObject<regIOobject>(name);
        if (!obj || obj->writeOpt() != IOobject::AUTO_WRITE || isA<objectRegistry>(*obj))
        {
            continue;
        }
        mkDir(timeDir/obj->local());
        OFstream os(timeDir/obj->local()/name, IOstream::BINARY);
        obj->writeHeader(os);
        obj->writeData(os);
        IOobject::writeEndDivider(os);
    }
    // what Time reads back on a restart: the time index (the checkpoint count) and deltaT0
    OFstream os(timeDir/"uniform"/"time");
    os.precision(17);
    os  << "FoamFile { version 2.0; format ascii; class dictionary; object time; }" << nl
        << "value " << runTime.value() << ';' << nl
        << "name \"" << runTime.timeName() << "\";" << nl
        << "index " << runTime.timeIndex() << ';' << nl
        << "deltaT " << runTime.deltaTValue() << ';' << nl
        << "deltaT0 " << runTime.deltaT0Value() << ';' << nl;
}


void Foam::idem::checkpointWriter::write(const couplingModel& coupling) const
{
    const Time& runTime = mesh_.time();
    const label k = runTime.timeIndex();
    const ex::CheckpointPlan plan = planOf(every_, dir_);
    if (!plan.dueBefore(k))
    {
        return;
    }
    std::string problem;
    if (Pstream::master())
    {
        try { ex::beginCheckpointPart(plan, k, ex::Side::Cfd); }
        catch (const ex::ExchangeError& e) { problem = e.what(); }
    }
    agree(problem.empty(), problem + " (see the master's log)");

    const fileName part(plan.partDir(k, ex::Side::Cfd, true));
    const fileName timeDir
    (
        Pstream::parRun()
      ? part/("processor" + Foam::name(Pstream::myProcNo()))/runTime.timeName()
      : part/runTime.timeName()
    );
    writeFields(timeDir);
    coupling.writeState(timeDir);
    agree(true, "");

    if (Pstream::master())
    {
        try
        {
            ex::commitCheckpointPart
            (
                plan, k, ex::Side::Cfd,
                {
                    {"side", "cfd"},
                    {"exchange", std::to_string(k)},
                    {"time", exact(runTime.value())},
                    {"timeName", runTime.timeName()},
                    {"deltaT", exact(runTime.deltaTValue())},
                    {"ranks", std::to_string(Pstream::nProcs())},
                    {"case", runTime.rootPath()/runTime.globalCaseName()}
                }
            );
        }
        catch (const ex::ExchangeError& e) { problem = e.what(); }
    }
    agree(problem.empty(), problem + " (see the master's log)");
    Info<< "iDEM: checkpoint " << k << " (time " << runTime.timeName() << ") in "
        << plan.partDir(k, ex::Side::Cfd, false).c_str() << nl << endl;
}
