/*---------------------------------------------------------------------------*\
    iDEM - polyhedral particles for LIGGGHTS 3.8 coupled to OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "couplingReport.H"

#include <fstream>
#include <string>
#include <vector>

namespace
{

//- The rows of an earlier coupling.csv up to time tEnd (a run continued from tEnd, e.g.
//  idem-run --resume, keeps the series before it and replaces what came after)
std::vector<std::string> rowsUpTo(const Foam::fileName& file, const Foam::scalar tEnd)
{
    std::vector<std::string> rows;
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line))
    {
        if (std::stod(line.substr(0, line.find(','))) > tEnd) break;
        rows.push_back(line);
    }
    return rows;
}

} // namespace


Foam::idem::couplingReport::couplingReport(const dictionary& coeffs, const fvMesh& mesh)
:
    outsideWarnings_(0),
    explicitWarnings_(0),
    spreadReported_(0),
    clampedReported_(0),
    placementWarnings_(0)
{
    if (coeffs.lookupOrDefault<bool>("log", true) && Pstream::master())
    {
        const fileName dir = mesh.time().globalPath()/"postProcessing"/"iDEM";
        mkDir(dir);
        const Time& runTime = mesh.time();
        const scalar tStart = runTime.value();  // the start time (-startTime: the resumed one)
        const std::vector<std::string> earlier =
            tStart > 0 && isFile(dir/"coupling.csv")
          ? rowsUpTo(dir/"coupling.csv", tStart + 0.5*runTime.deltaTValue())
          : std::vector<std::string>();
        log_.reset(new OFstream(dir/"coupling.csv"));
        log_()
            << "time,demStep,particles,outside,particleVolume,solidVolume,lostVolume,"
            << "minVoidfraction,dragX,dragY,dragZ,fluidSourceX,fluidSourceY,fluidSourceZ,"
            << "forceX,forceY,forceZ" << endl;
        for (const std::string& row : earlier)
        {
            log_() << row.c_str() << nl;
        }
        log_().precision(12);
    }
}


void Foam::idem::couplingReport::warnOutside(const label outside, const word& timeName)
{
    if (outside > 0 && outsideWarnings_ < 5)
    {
        ++outsideWarnings_;
        WarningInFunction
            << "iDEM: " << outside << " particles lie outside the fluid mesh at time "
            << timeName << "; they get no fluid force" << endl;
    }
}


void Foam::idem::couplingReport::checkExplicitDrag
(
    const scalar rMax,
    const scalar minimum,
    const word& timeName
)
{
    if (rMax > 2 && explicitWarnings_ < 3)
    {
        ++explicitWarnings_;
        WarningInFunction
            << "iDEM at time " << timeName << ": explicit drag is unstable:"
            << " dt Ksl/(rho n) reaches " << rMax << " (> 2) in a cell"
            << " (n there >= voidFractionModel 'minimum' " << minimum
            << "). Use 'implicit yes' (iDEMCoeffs and fix couple/foam), a smaller"
            << " deltaT or a larger 'minimum'." << endl;
    }
}


void Foam::idem::couplingReport::warnPlacement
(
    const label spread,
    const label clamped,
    const label cells,
    const scalar lost,
    const voidFractionModel& model,
    const word& timeName
)
{
    if
    (
        (spread != spreadReported_ || clamped != clampedReported_)
     && placementWarnings_ < 10
    )
    {
        ++placementWarnings_;
        spreadReported_ = spread;
        clampedReported_ = clamped;
        if (spread > 0)
        {
            WarningInFunction
                << "iDEM at time " << timeName << ": " << spread << " of "
                << cells << " cells held more"
                << " particle volume than (1 - minimum) of the cell (voidFractionModel"
                << " 'minimum' " << model.minimum() << "); "
                << (model.redistributionSweeps() > 0
                    ? "the excess and those particles' force shares were moved to cells with"
                      " room within 'redistributionSweeps' "
                      + std::to_string(model.redistributionSweeps())
                      + " face-neighbour layers. "
                    : std::string("'redistributionSweeps 0': the excess is not moved. ")).c_str()
                << clamped << " cells were clamped to n = minimum with volume left over."
                << (placementWarnings_ == 10 ? " (last such message)" : "") << endl;
        }
    }
    if (lost > 0)
    {
        Info<< "iDEM: warning: " << lost << " m^3 of particle volume could not be placed"
            << " under the void-fraction minimum " << model.minimum()
            << " (" << clamped << " cells clamped; no room within 'redistributionSweeps' "
            << model.redistributionSweeps() << " layers)" << nl;
    }
}


void Foam::idem::couplingReport::summarise(const balances& b) const
{
    Info<< "iDEM: DEM step " << b.demStep << ", " << b.particles << " particles";
    if (b.outside) Info<< " (+" << b.outside << " outside)";
    Info<< ", solid volume " << b.solidVolume << " of " << b.particleVolume
        << ", min n " << b.minVoidfraction << ", drag sum " << b.drag
        << ", fluid source " << b.fluidSource << nl;
}


void Foam::idem::couplingReport::record(const balances& b)
{
    if (log_.valid())
    {
        log_()
            << b.time << ',' << b.demStep << ',' << b.particles << ',' << b.outside
            << ',' << b.particleVolume << ',' << b.solidVolume << ',' << b.lostVolume
            << ',' << b.minVoidfraction
            << ',' << b.drag.x() << ',' << b.drag.y() << ',' << b.drag.z()
            << ',' << b.fluidSource.x() << ',' << b.fluidSource.y() << ','
            << b.fluidSource.z()
            << ',' << b.force.x() << ',' << b.force.y() << ',' << b.force.z() << endl;
    }
}
