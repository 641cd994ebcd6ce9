// proppant-harness, fracturePICFoam: one row of the proppant balance file.
// SPDX-License-Identifier: GPL-3.0-or-later

{
    scalar injected = 0;
    forAll(kinematicCloud.injectors(), i)
    {
        injected += kinematicCloud.injectors()[i].massInjected();
    }
    // massInSystem() is this rank's; massInjected() and massEscaped() are
    // already sums over the ranks
    const scalar inSlot =
        returnReduce(kinematicCloud.massInSystem(), sumOp<scalar>());
    const scalar escaped = escapedMassPtr->massEscaped();
    const label nParcels = returnReduce(kinematicCloud.size(), sumOp<label>());
    // The parcel load of the busiest rank: max/mean is the run's imbalance
    const label maxPerRank =
        returnReduce(kinematicCloud.size(), maxOp<label>());
    if (balanceFile.valid())
    {
        balanceFile()
            << runTime.value() << ' ' << inSlot << ' ' << injected << ' '
            << escaped << ' ' << inSlot + escaped - injected << ' '
            << nParcels << ' ' << fluid.thetaMax() << ' ' << maxPerRank
            << endl;
    }
}
