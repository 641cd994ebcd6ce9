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

Info<< "Constructing kinematicCloud" << endl;
basicKinematicMPPICCloud kinematicCloud
(
    "kinematicCloud", fluid.rho(), fluid.U(), fluid.mu(), controls.g()
);

const packingProjection<basicKinematicMPPICCloud> projection
(
    kinematicCloud.particleProperties().subOrEmptyDict("packingProjection"),
    controls.g().value()
);

fluid.setPhaseFraction(kinematicCloud.theta());
