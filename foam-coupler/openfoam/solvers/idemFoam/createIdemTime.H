// createIdemTime.H - OpenFOAM's createTime.H, or with -startTime T the same controlDict with
// startFrom startTime and startTime T (OpenFOAM's own restart from time T: fields and
// uniform/time read from there), its write times those of the run from its first start
// (resumedTime.H; docs/idemFoam.md)

Foam::Info<< "Create time\n" << Foam::endl;

Foam::autoPtr<Foam::Time> runTimePtr;
if (args.found("startTime"))
{
    const Foam::fileName controlDictFile
    (
        args.rootPath()/args.globalCaseName()/"system"/Foam::Time::controlDictName
    );
    Foam::IFstream is(controlDictFile);
    if (!is.good())
    {
        FatalErrorInFunction
            << "cannot read " << controlDictFile << Foam::exit(Foam::FatalError);
    }
    Foam::dictionary controlDict(is);
    controlDict.set("startFrom", Foam::word("startTime"));
    // a dictionary entry holds its value as text written at IOstream's default precision (6):
    // 17 digits, so that the resumed time is the interrupted run's to the bit
    const unsigned oldDefault = Foam::IOstream::defaultPrecision(17);
    controlDict.set("startTime", std::strtod(args["startTime"].c_str(), nullptr));
    Foam::IOstream::defaultPrecision(oldDefault);
    runTimePtr.reset(new Foam::idem::resumedTime(controlDict, args.rootPath(), args.caseName()));
    const int oldPrecision = Foam::Info().precision(17);
    Foam::Info<< "Starting at time " << runTimePtr().timeName() << " (-startTime "
        << runTimePtr().value() << ")" << Foam::nl << Foam::endl;
    Foam::Info().precision(oldPrecision);
}
else
{
    runTimePtr.reset(new Foam::Time(Foam::Time::controlDictName, args));
}
Foam::Time& runTime = runTimePtr();
