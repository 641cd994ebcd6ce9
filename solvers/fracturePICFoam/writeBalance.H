// proppant-harness, fracturePICFoam: one row of the proppant balance file.
// SPDX-License-Identifier: GPL-3.0-or-later

{
    scalar injected = 0;
    forAll(kinematicCloud.injectors(), i)
    {
        injected += kinematicCloud.injectors()[i].massInjected();
    }
    const scalar inSlot = kinematicCloud.massInSystem();
    const scalar escaped = escapedMassPtr->massEscaped();
    const label nParcels = returnReduce(kinematicCloud.size(), sumOp<label>());
    if (balanceFile.valid())
    {
        balanceFile()
            << runTime.value() << ' ' << inSlot << ' ' << injected << ' '
            << escaped << ' ' << inSlot + escaped - injected << ' '
            << nParcels << ' ' << fluid.thetaMax() << endl;
    }
}
