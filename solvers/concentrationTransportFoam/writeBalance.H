// proppant-harness, concentrationTransportFoam: one row of the proppant balance file.
// SPDX-License-Identifier: GPL-3.0-or-later

{
    addProfiling(balance, "concentrationTransport::balance");
    const scalar inventory = proppantInventory();
    const scalar error = (inventory - inventory0) - (proppantIn - proppantOut);
    if (balanceFile.valid())
    {
        balanceFile()
            << runTime.value() << ' ' << inventory << ' ' << proppantIn << ' '
            << proppantOut << ' ' << error << endl;
    }
}
