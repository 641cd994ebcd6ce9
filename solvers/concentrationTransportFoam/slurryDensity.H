// proppant-harness, concentrationTransportFoam: the slurry density of several classes.
// SPDX-License-Identifier: GPL-3.0-or-later

// With proppant classes each brings its own density:
// rho_s = rho_f (1 - C) + sum_i rho_i C_i.
if (classSettling)
{
    rho = rhoF*(1 - C);
    forAll(classC, i)
    {
        rho += dimensionedScalar
        (
            "rhoP", dimDensity, classSettling->closures(i).rhoParticle()
        )*classC[i];
    }
}
