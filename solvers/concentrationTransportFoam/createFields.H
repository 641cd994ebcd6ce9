// proppant-harness, concentrationTransportFoam: parameters, controls and fields.
// SPDX-License-Identifier: GPL-3.0-or-later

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

// Every registry entry present, before anything can fail on the values.
checkCaseParameters(caseParameters, runTime, args.executable());

const proppantClosures closures(caseParameters);
checkTimeStep(caseParameters, runTime, closures);
const kynchSettlingFlux settling(closures);
const concentrationControls controls(caseParameters, mesh);

const dimensionedVector g
(
    "g", dimAcceleration, caseParameters.get<vector>("gravity")
);
const vector gHat(g.value()/max(mag(g.value()), VSMALL));

Info<< "Closures: rho_f " << closures.rhoFluid() << " mu_f "
    << closures.muFluid() << " rho_p " << closures.rhoParticle()
    << " d " << closures.dParticle() << " Ccp " << closures.closePacking()
    << nl << "Kynch flux peak " << settling.Fpeak() << " m/s at C = "
    << settling.Cpeak() << "; settling " << controls.settling()
    << ", slurry viscosity " << controls.slurryViscosity() << nl << endl;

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

// Proppant classes (caseParameters' proppantClasses): a concentration field
// each, C.<class>; C is then their sum (its boundary conditions the total's).
// Without classes, C itself is the one proppant's.
autoPtr<multiClassSettling> classSettling;
PtrList<volScalarField> classC;
if (multiClassSettling::active(caseParameters))
{
    classSettling.reset(new multiClassSettling(closures, caseParameters));
    classC.setSize(classSettling->size());
    forAll(classC, i)
    {
        const word name("C." + classSettling->names()[i]);
        Info<< "Reading field " << name << nl << endl;
        classC.set
        (
            i,
            new volScalarField
            (
                IOobject(name, runTime.timeName(), mesh, IOobject::MUST_READ,
                         IOobject::AUTO_WRITE),
                mesh
            )
        );
        checkVolumeFraction(classC[i], closures);
    }
    // (the cells only: the conditions need phiS; the time loop corrects them)
    C.primitiveFieldRef() = Zero;
    forAll(classC, i)
    {
        C.primitiveFieldRef() += classC[i].primitiveField();
    }
    checkVolumeFraction(C, closures);
}
// The fields the concentration update advances
UPtrList<volScalarField> transported(classC.size() ? classC.size() : 1);
if (classC.size())
{
    forAll(classC, i) { transported.set(i, &classC[i]); }
}
else
{
    transported.set(0, &C);
}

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

// Aperture w: caseParameters' apertureProfile (slotAperture); with the
// uniform profile the field of 0/aperture, so that a user can give any field.
const slotAperture& slot = slotAperture::New(mesh);
volScalarField aperture
(
    IOobject("aperture", runTime.timeName(), mesh,
             IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar
    (
        "aperture", dimLength, readParameter(caseParameters, "aperture")
    )
);
if (!slot.uniform())
{
    aperture = slot.ratio()*dimensionedScalar("w", dimLength, slot.nominal());
}

// Aperture relative to the mesh thickness: turns mesh fluxes into w-weighted
// depth-averaged fluxes.
const volScalarField apertureRatio("apertureRatio", aperture/meshThickness);
// Cell capacity [m3]: the particle volume per unit C, V w/thickness.
const scalarField capacity(mesh.V().field()*apertureRatio.primitiveField());
// At the faces: the profile itself where there is one (exact at a port or an
// inlet face), else the interpolated field
const surfaceScalarField apertureRatioF
(
    "apertureRatioF",
    slot.uniform()
  ? fvc::interpolate(aperture)/meshThickness
  : slot.ratioFace()*dimensionedScalar("w", dimLength, slot.nominal())
   /meshThickness
);
// w^3/12 per mesh thickness: the mobility w^3/(12 mu) without the viscosity.
const surfaceScalarField apertureMobility
(
    "apertureMobility",
    slot.uniform()
  ? pow3(fvc::interpolate(aperture))/(12*meshThickness)
  : pow3(apertureRatioF*meshThickness)/(12*meshThickness)
);

// Settling direction through each face, weighted by the aperture ratio.
const surfaceScalarField gDotSf("gDotSf", (gHat & mesh.Sf())*apertureRatioF);

// Courant contribution of the fastest settling wave (constant in time).
const scalarField settlingWaveSum
(
    (classSettling ? classSettling->maxWaveSpeed() : settling.maxWaveSpeed())
   *fvc::surfaceSum(mag(gDotSf))().primitiveField()
);

Info<< "Calculating field g.h\n" << endl;
const volScalarField gh("gh", g & mesh.C());
const surfaceScalarField ghf("ghf", g & mesh.Cf());

const dimensionedScalar rhoF("rhoF", dimDensity, closures.rhoFluid());
const dimensionedScalar rhoP("rhoP", dimDensity, closures.rhoParticle());

// The fixed part of the buoyancy exchange rate (buoyancySubSteps.H),
// lambda = this |dC/dy|_f/mu_f: the face's cell height (the mesh is one cell
// thick) over the distance between its cell centres, squared, on faces
// across gravity only.
const surfaceScalarField buoyancyExchangeFactor
(
    "buoyancyExchangeFactor",
    2*apertureMobility/apertureRatioF*mag(g)*(rhoP - rhoF)
   *sqr(mesh.magSf()/meshThickness*mesh.deltaCoeffs())
   *(1 - sqr((mesh.Sf()/mesh.magSf()) & gHat))
);

volScalarField rho
(
    IOobject("rhoSlurry", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    rhoF*(1 - C) + rhoP*C
);
#include "slurryDensity.H"

volScalarField mu
(
    IOobject("muSlurry", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    controls.slurryViscosity()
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

// The face interpolation of C's convection (fvSchemes div(phiS,C)), selected
// once; every concentration stage's fluxes come from it (convectiveFluxes).
const tmp<surfaceInterpolationScheme<scalar>> CInterpolation
(
    convectionInterpolation(mesh, phiS, "div(phiS,C)")
);

// Global bounds of the bounded-flux limiter
const Pair<scalar> CBounds(controls.limiterBounds(C, closures.closePacking()));
const scalar CLower = CBounds.first();
const scalar CUpper = CBounds.second();
controls.report(CBounds);

// Particle velocity u_p = u_s + (1 - C) v(C) g/|g| (Eq. 5), for output.
volVectorField Up
(
    IOobject("Up", runTime.timeName(), mesh, IOobject::NO_READ,
             IOobject::AUTO_WRITE),
    Us
);

// Pressure solve (pEqn.H): the last step's initial residual, and the solved
// pressures of the last steps, newest first, for the extrapolated start.
scalar p_rghLastInitialResidual = GREAT;
// The round-off floor of the pressure solve, once one has stalled (pEqn.H)
scalar p_rghRoundOff = 0;
List<scalarField> p_rghHistory(controls.pressureExtrapolationOrder() + 1);
label p_rghHistorySize = 0;

label pRefCell = 0;
scalar pRefValue = 0;
setRefCell(p_rgh, controls.pressureControls(), pRefCell, pRefValue);
