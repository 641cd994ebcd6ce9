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
const kynchSettlingFlux settling(closures);

const Switch settlingOn(caseParameters.get<Switch>("settling"));
const Switch slurryViscosityOn(caseParameters.get<Switch>("slurryViscosity"));
const scalar leakOffRate(caseParameters.get<scalar>("leakOffRate"));
const scalar maxCourant(caseParameters.get<scalar>("maxCourant"));
const word timeIntegration(caseParameters.get<word>("timeIntegration"));
if (timeIntegration != "Euler" && timeIntegration != "RK3")
{
    FatalIOErrorInFunction(caseParameters)
        << "timeIntegration " << timeIntegration << " is not one of Euler, RK3"
        << exit(FatalIOError);
}
// WENO5 (div(phiS,C) Gauss WENO5) needs SSP-RK3: forward Euler is unstable
// with a fifth-order upwind-biased reconstruction.
bool WENO5Convection = false;
OStringStream convectionName;
{
    const ITstream& divC = mesh.divScheme("div(phiS,C)");
    forAll(divC, i)
    {
        if (divC[i].isWord() && divC[i].wordToken() == "WENO5")
        {
            WENO5Convection = true;
        }
        convectionName << (i ? " " : "") << divC[i];
    }
}
if (WENO5Convection && timeIntegration != "RK3")
{
    WarningInFunction
        << "div(phiS,C) is WENO5, which needs SSP Runge-Kutta 3: "
        << "timeIntegration " << timeIntegration << " replaced by RK3" << endl;
}
const bool rungeKutta3(timeIntegration == "RK3" || WENO5Convection);

// Flow model: darcy (the pressure equation gives phiS every step) or
// prescribed (phiS from the initial Us field, no pressure solve: for
// verification of the transport alone).
const word flowModel(caseParameters.lookupOrDefault<word>("flowModel", "darcy"));
if (flowModel != "darcy" && flowModel != "prescribed")
{
    FatalIOErrorInFunction(caseParameters)
        << "flowModel " << flowModel << " is not one of darcy, prescribed"
        << exit(FatalIOError);
}
const bool prescribedFlow(flowModel == "prescribed");

// Global-bounds flux limiter (boundedFluxLimiter): auto = on for WENO5.
const word boundedConvectionMode
(
    caseParameters.lookupOrDefault<word>("boundedConvection", "auto")
);
if
(
    boundedConvectionMode != "auto" && boundedConvectionMode != "on"
 && boundedConvectionMode != "off"
)
{
    FatalIOErrorInFunction(caseParameters)
        << "boundedConvection " << boundedConvectionMode
        << " is not one of auto, on, off" << exit(FatalIOError);
}
const bool boundedConvection
(
    boundedConvectionMode == "on"
 || (boundedConvectionMode == "auto" && WENO5Convection)
);

const dimensionedVector g
(
    "g", dimAcceleration, caseParameters.get<vector>("gravity")
);
const vector gHat(g.value()/max(mag(g.value()), VSMALL));

Info<< "Closures: rho_f " << closures.rhoFluid() << " mu_f "
    << closures.muFluid() << " rho_p " << closures.rhoParticle()
    << " d " << closures.dParticle() << " Ccp " << closures.closePacking()
    << nl << "Kynch flux peak " << settling.Fpeak() << " m/s at C = "
    << settling.Cpeak() << "; settling " << settlingOn
    << ", slurry viscosity " << slurryViscosityOn << nl << endl;

// Thickness of the one-cell-thick mesh: the empty direction's span.
dimensionedScalar meshThickness("meshThickness", dimLength, Zero);
{
    const Vector<label>& geomD = mesh.geometricD();
    label emptyDir = -1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (geomD[d] < 0) { emptyDir = d; }
    }
    if (emptyDir < 0 || mesh.nGeometricD() != 2)
    {
        FatalErrorInFunction
            << "concentrationTransportFoam needs a one-cell-thick 2D mesh"
            << " with empty front and back patches (the aperture direction)"
            << exit(FatalError);
    }
    meshThickness.value() = mesh.bounds().span()[emptyDir];
}

Info<< "Reading field C\n" << endl;
volScalarField C
(
    IOobject("C", runTime.timeName(), mesh, IOobject::MUST_READ,
             IOobject::AUTO_WRITE),
    mesh
);
checkVolumeFraction(C, closures);

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject("p_rgh", runTime.timeName(), mesh, IOobject::MUST_READ,
             IOobject::AUTO_WRITE),
    mesh
);

mesh.setFluxRequired(p_rgh.name());

Info<< "Reading field Us (slurry velocity; its BCs give the inlet flux)\n"
    << endl;
volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::MUST_READ,
             IOobject::AUTO_WRITE),
    mesh
);

// Aperture w: a field, so that a user can give a varying aperture.
volScalarField aperture
(
    IOobject("aperture", runTime.timeName(), mesh,
             IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar
    (
        "aperture", dimLength, caseParameters.get<scalar>("aperture")
    )
);

// Aperture relative to the mesh thickness: turns mesh fluxes into w-weighted
// depth-averaged fluxes.
const volScalarField apertureRatio("apertureRatio", aperture/meshThickness);
// Cell capacity [m3]: the particle volume per unit C, V w/thickness.
const scalarField capacity(mesh.V().field()*apertureRatio.primitiveField());
const surfaceScalarField apertureRatioF
(
    "apertureRatioF", fvc::interpolate(aperture)/meshThickness
);
// w^3/12 per mesh thickness: the mobility w^3/(12 mu) without the viscosity.
const surfaceScalarField apertureMobility
(
    "apertureMobility", pow3(fvc::interpolate(aperture))/(12*meshThickness)
);

// Settling direction through each face, weighted by the aperture ratio.
const surfaceScalarField gDotSf("gDotSf", (gHat & mesh.Sf())*apertureRatioF);

// Courant contribution of the fastest settling wave (constant in time).
const scalarField settlingWaveSum
(
    settling.maxWaveSpeed()*fvc::surfaceSum(mag(gDotSf))().primitiveField()
);

Info<< "Calculating field g.h\n" << endl;
const volScalarField gh("gh", g & mesh.C());
const surfaceScalarField ghf("ghf", g & mesh.Cf());

const dimensionedScalar rhoF("rhoF", dimDensity, closures.rhoFluid());
const dimensionedScalar rhoP("rhoP", dimDensity, closures.rhoParticle());

volScalarField rho
(
    IOobject("rhoSlurry", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    rhoF*(1 - C) + rhoP*C
);

volScalarField mu
(
    IOobject("muSlurry", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    slurryViscosityOn
  ? closures.viscosity(C)()
  : volScalarField
    (
        IOobject("muFluid", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("muF", dimDynamicViscosity, closures.muFluid())
    )
);

volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    p_rgh + rho*gh
);

// Slurry volume flux through the faces [m3/s], aperture-weighted.
surfaceScalarField phiS
(
    IOobject("phiS", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT,
             IOobject::AUTO_WRITE),
    (fvc::interpolate(Us) & mesh.Sf())*apertureRatioF
);

// First-order upwind face values of C: the low-order flux of the limiter.
const upwind<scalar> upwindC(mesh, phiS);

// Bounds of the limiter: convectionBounds (low high) if given; else [0, Ccp]
// with settling (the bank packs to Ccp); without settling the maximum
// principle of the initial data and the boundary values.
scalar CLower = 0;
scalar CUpper = closures.closePacking();
if (caseParameters.found("convectionBounds"))
{
    const Pair<scalar> bounds(caseParameters.get<Pair<scalar>>("convectionBounds"));
    CLower = bounds.first();
    CUpper = bounds.second();
}
else if (!settlingOn)
{
    CLower = min(C.primitiveField());
    CUpper = max(C.primitiveField());
    forAll(C.boundaryField(), patchi)
    {
        const scalarField& Cb = C.boundaryField()[patchi];
        if (Cb.size())
        {
            CLower = min(CLower, min(Cb));
            CUpper = max(CUpper, max(Cb));
        }
    }
    reduce(CLower, minOp<scalar>());
    reduce(CUpper, maxOp<scalar>());
}
Info<< "Convection: " << (WENO5Convection ? word("WENO5") : word("div(phiS,C)"))
    << " (" << convectionName.str().c_str() << ")"
    << ", " << (rungeKutta3 ? "SSP-RK3" : "forward Euler")
    << ", bounded-flux limiter "
    << (boundedConvection ? "on" : "off");
if (boundedConvection)
{
    Info<< " with global bounds [" << CLower << ", " << CUpper << "]";
}
Info<< "; flow " << flowModel << nl << endl;

// Particle velocity u_p = u_s + (1 - C) v(C) g/|g| (Eq. 5), for output.
volVectorField Up
(
    IOobject("Up", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    Us
);

// Pressure convergence rules (see pEqn.H).
const dictionary& pressureControls
(
    mesh.solutionDict().subDict("concentrationTransport")
);
const scalar fullSolveAboveResidual
(
    pressureControls.get<scalar>("fullSolveAboveResidual")
);
const scalar maxFinalResidual
(
    pressureControls.get<scalar>("maxFinalResidual")
);
scalar p_rghLastInitialResidual = GREAT;

// Each pressure solve starts from p_rgh extrapolated from the last steps
// (order 0: the last pressure; 1: linear; 2: quadratic), so that the start
// error is of that order in the per-step change and the solve is short.
const label pressureExtrapolationOrder
(
    pressureControls.lookupOrDefault<label>("pressureExtrapolationOrder", 2)
);
if (pressureExtrapolationOrder < 0 || pressureExtrapolationOrder > 2)
{
    FatalIOErrorInFunction(pressureControls)
        << "pressureExtrapolationOrder " << pressureExtrapolationOrder
        << " is not 0, 1 or 2" << exit(FatalIOError);
}
// The solved pressures of the last steps, newest first.
List<scalarField> p_rghHistory(pressureExtrapolationOrder + 1);
label p_rghHistorySize = 0;

label pRefCell = 0;
scalar pRefValue = 0;
setRefCell
(
    p_rgh, pressureControls,
    pRefCell, pRefValue
);
