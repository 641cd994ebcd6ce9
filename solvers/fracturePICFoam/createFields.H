// proppant-harness, fracturePICFoam: parameters, controls, the fluid and the cloud.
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
const fracturePICControls controls(caseParameters);

slotFluid fluid(mesh, pimple, closures, controls);

// The local aperture where it varies, written for ParaView and the harness
const slotAperture& slot = slotAperture::New(mesh);
autoPtr<volScalarField> apertureField;
if (!slot.uniform())
{
    apertureField.reset
    (
        new volScalarField
        (
            IOobject
            (
                "aperture", runTime.timeName(), mesh,
                IOobject::NO_READ, IOobject::AUTO_WRITE
            ),
            slot.ratio()*dimensionedScalar("w", dimLength, slot.nominal())
        )
    );
}

Info<< "Constructing kinematicCloud" << endl;
// OpenFOAM's MPPIC cloud, its summary printed at written times (slotCloud.H)
slotCloud kinematicCloud
(
    "kinematicCloud", fluid.rho(), fluid.U(), fluid.mu(), controls.g()
);

// The injection positions come from the cloud's random numbers: seed 0 is
// OpenFOAM's own default (each processor seeds with its number).
// A run that goes on from a written time (Allrun's rebalancing) mixes that
// step's index in: its injections do not repeat the first run's numbers.
label seed = controls.randomSeed()*Pstream::nProcs() + Pstream::myProcNo();
if (runTime.timeIndex() > 0)
{
    const uint64_t mixed =
        uint64_t(seed) ^ (uint64_t(runTime.timeIndex())*2654435761u);
    seed = label(mixed & 0x7fffffff);
}
kinematicCloud.rndGen().reset(seed);
Info<< "Random seed of the cloud: " << kinematicCloud.rndGen().seed()
    << " (randomSeed " << controls.randomSeed() << ")" << nl << endl;

const packingProjection<basicKinematicMPPICCloud> projection
(
    kinematicCloud.particleProperties().subOrEmptyDict("packingProjection"),
    controls.g().value()
);

// The particle fraction the fluid, the particle stress and the packing
// barrier see, registered on the mesh (particleFraction) before the cloud's
// forces first cache their fields
particleFractionField<basicKinematicMPPICCloud> particleFraction
(
    kinematicCloud
);

fluid.setPhaseFraction(particleFraction());

// Each patch injection's proppant against its inlet's slurry flow (1 %)
checkInjectionRates(kinematicCloud, fluid.U(), caseParameters);
