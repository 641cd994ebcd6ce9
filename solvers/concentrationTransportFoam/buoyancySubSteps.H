// proppant-harness, concentrationTransportFoam: how many pressure-and-
// concentration sub-steps this step needs.
// SPDX-License-Identifier: GPL-3.0-or-later

// A density difference between side-by-side cells drives a flow that evens
// it out: at a bed top the denser column's heavy layer flows out below and
// clear fluid flows in above. Across a face whose normal is horizontal the
// rate of that exchange is about
//     lambda = 2 (w^2/12 mu) g (rho_p - rho_f) |dC/dy| dy^2/dx^2,
// (the exchange flux M g dRho dy/dx through the face's height dy, carrying
// the vertical difference |dC/dy| dy in and out of a cell dx dy). With
// mu = 1 mPa s in a 7.6 mm slot and a bed top rising from 0.07 to 0.6 over
// one cell it is about 1e3 1/s: a 5 ms explicit step overshoots the damped
// exchange and the error grows as an alternation of neighbouring columns.
// The step is therefore split so that dt lambda <= maxBuoyancyNumber, the
// pressure re-solved at each part.
label nBuoyancy = 1;
scalar buoyancyRate = 0;
if (!controls.prescribedFlow())
{
    addProfiling(buoyancy, "concentrationTransport::buoyancyRate");
    // lambda = buoyancyExchangeFactor |dC/dy|_f/mu_f (createFields.H)
    const surfaceScalarField dCdy
    (
        mag(fvc::interpolate(fvc::grad(C)) & gHat)
    );
    const surfaceScalarField lambda
    (
        buoyancyExchangeFactor*dCdy/fvc::interpolate(mu)
    );
    buoyancyRate = gMax(lambda.primitiveField());
    nBuoyancy = max
    (
        1,
        label
        (
            std::ceil
            (
                buoyancyRate*runTime.deltaTValue()/controls.maxBuoyancyNumber()
              - 1e-9
            )
        )
    );
}
const scalar stepDt = runTime.deltaTValue()/nBuoyancy;
