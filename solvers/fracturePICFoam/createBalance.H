// proppant-harness, fracturePICFoam: the proppant balance file.
// SPDX-License-Identifier: GPL-3.0-or-later

// Proppant balance, every step: mass in the slot (parcels), injected and
// escaped [kg], their balance, the parcel count and the largest particle
// fraction. The escaped mass is the escapedMass cloud function's.
typedef EscapedMass<basicKinematicMPPICCloud::kinematicCloudType> escapedMassType;
const escapedMassType* escapedMassPtr = nullptr;
forAll(kinematicCloud.functions(), i)
{
    const auto& function = kinematicCloud.functions()[i];
    if (isA<escapedMassType>(function))
    {
        escapedMassPtr = &refCast<const escapedMassType>(function);
    }
}
if (!escapedMassPtr)
{
    FatalIOErrorInFunction(kinematicCloud.particleProperties())
        << "cloudFunctions has no escapedMass function (type escapedMass;"
        << " patches: the escape patches): the proppant balance needs it"
        << exit(FatalIOError);
}

autoPtr<OFstream> balanceFile
(
    proppantBalanceFile
    (
        runTime,
        {
            "time", "massInSlot", "massInjected", "massEscaped",
            "balanceError", "nParcels", "maxParticleFraction",
            "maxParcelsPerRank"
        },
        "Proppant mass [kg]; balanceError = massInSlot + massEscaped - "
        "massInjected; maxParticleFraction: largest cell value this step, "
        "before the fluid-equation cap; maxParcelsPerRank: the most parcels "
        "one MPI rank holds (= nParcels in a serial run)"
    )
);
