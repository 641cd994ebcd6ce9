// Parameters: everything physical comes from constant/caseParameters.
IOdictionary caseParameters
(
    IOobject
    (
        "caseParameters",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

const proppantClosures closures(caseParameters);
checkCaseParameters(caseParameters, closures, runTime);

const dimensionedVector g
(
    "g", dimAcceleration, caseParameters.get<vector>("gravity")
);
const dimensionedScalar aperture
(
    "aperture", dimLength, caseParameters.get<scalar>("aperture")
);
const dimensionedScalar leakOffRate
(
    "leakOffRate", dimless/dimTime, caseParameters.get<scalar>("leakOffRate")
);
const scalar minFluidFraction
(
    caseParameters.get<scalar>("minFluidFraction")
);
const Switch wallFrictionOn(caseParameters.get<Switch>("wallFriction"));

Info<< "Reading field U (fluid velocity)\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ,
             IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field p (net kinematic pressure, hydrostatic part removed)\n"
    << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ,
             IOobject::AUTO_WRITE),
    mesh
);

surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT,
             IOobject::AUTO_WRITE),
    fvc::flux(U)
);

label pRefCell = 0;
scalar pRefValue = 0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

const dimensionedScalar rhoFluid("rhoFluid", dimDensity, closures.rhoFluid());
const dimensionedScalar nuFluid
(
    "nuFluid", dimViscosity, closures.muFluid()/closures.rhoFluid()
);

// Carrier-fluid fields the cloud interpolates (names used in
// kinematicCloudProperties: rho, U, mu).
volScalarField rho
(
    IOobject("rho", runTime.timeName(), mesh),
    mesh,
    rhoFluid
);
volScalarField mu
(
    IOobject("mu", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar("mu", dimDynamicViscosity, closures.muFluid())
);

// Fluid volume fraction (the drag model reads it by name) and the particle
// volume fraction written for comparisons.
volScalarField alphac
(
    IOobject("alpha.fluid", runTime.timeName(), mesh,
             IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("one", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);
volScalarField alphaP
(
    IOobject("alphaP", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    1 - alphac
);

Info<< "Constructing kinematicCloud" << endl;
basicKinematicMPPICCloud kinematicCloud("kinematicCloud", rho, U, mu, g);

// Packing projection (packingProjection.H), kinematicCloudProperties
// packingProjection { active; alphaPacked; tolerance; maxSweeps; }
struct
{
    Switch active;
    scalar alphaPacked;
    scalar tolerance;
    label maxSweeps;
} projection;
{
    const dictionary& dict =
        kinematicCloud.particleProperties().subOrEmptyDict("packingProjection");
    projection.active = dict.getOrDefault<Switch>("active", false);
    projection.alphaPacked =
        projection.active ? dict.get<scalar>("alphaPacked") : scalar(1);
    projection.tolerance = dict.getOrDefault<scalar>("tolerance", 0.02);
    projection.maxSweeps = dict.getOrDefault<label>("maxSweeps", 50);
    if
    (
        projection.active
     && !(projection.alphaPacked > 0 && projection.alphaPacked < 1
       && projection.tolerance >= 0 && projection.maxSweeps > 0)
    )
    {
        FatalIOErrorInFunction(dict)
            << "packingProjection needs 0 < alphaPacked < 1, tolerance >= 0, "
            << "maxSweeps > 0" << exit(FatalIOError);
    }
    Info<< "Packing projection: " << (projection.active ? "on" : "off");
    if (projection.active)
    {
        Info<< ", cells above " << projection.alphaPacked + projection.tolerance
            << " are brought back to " << projection.alphaPacked;
    }
    Info<< nl << endl;
}

// Largest particle fraction of a cell this step, before the cap (balance file).
scalar thetaMax = 0;

// Update the phase fractions from the initial parcels.
alphaP = min(kinematicCloud.theta(), 1 - minFluidFraction);
alphac = 1 - alphaP;
alphac.correctBoundaryConditions();

surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));
surfaceScalarField alphaPhi("alphaPhi", alphacf*phi);

// Wall friction coefficient 12 mu(alpha_p)/(rho_f w^2) [1/s], written so a
// user can see where the slot resists the flow.
volScalarField Kwall
(
    IOobject("Kwall", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar("zero", dimless/dimTime, Zero)
);
