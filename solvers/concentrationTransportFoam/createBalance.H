// proppant-harness, concentrationTransportFoam: the proppant balance and its file.
// SPDX-License-Identifier: GPL-3.0-or-later

// Proppant balance: particle volume [m3] in the domain and through the
// boundary since the start time (a patch's net flux counts as in or out).
scalar proppantIn = 0;
scalar proppantOut = 0;

auto proppantInventory = [&]()
{
    return gSum(C.primitiveField()*capacity);
};
const scalar inventory0 = proppantInventory();

autoPtr<OFstream> balanceFile
(
    proppantBalanceFile
    (
        runTime,
        {"time", "inventory", "cumulativeIn", "cumulativeOut", "balanceError"},
        "Proppant particle volume [m3]: multiply by rhoParticle for kg"
    )
);
if (balanceFile.valid())
{
    balanceFile() << runTime.value() << ' ' << inventory0 << " 0 0 0" << endl;
}
