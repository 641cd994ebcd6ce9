// proppant-harness, concentrationTransportFoam: the concentration update.
// SPDX-License-Identifier: GPL-3.0-or-later

// Concentration (Eq. 2): d(C w)/dt + div(C w u_p) = 0, with the particle flux
// = C phiS (scheme div(phiS,C)) + the Godunov Kynch settling flux.
// Explicit, sub-cycled on Courant (OpenFOAM's cell sense, 0.5 sum|phi| dt/V,
// settling waves included; maxCourant 0.5 by default): forward Euler (TVD for
// TVD schemes at Courant <= 0.5) or the three-stage SSP Runge-Kutta of Shu &
// Osher (1988), which WENO5 needs (forced with WENO5). With boundedConvection
// (auto: on for WENO5) every stage's flux is limited toward first-order
// upwind so that the stage, a forward-Euler step, stays within the global
// bounds [CLower, CUpper] (boundedFluxLimiter.H); the RK3 stages are convex
// combinations of such steps, so the step stays within them too. The
// upwind step the limiter falls back to is bounded for Courant <= 1.
{
    addProfiling(CEqn, "concentrationTransport::CEqn");
    // Courant number of the slurry flux plus the fastest settling wave.
    scalarField sumPhi(fvc::surfaceSum(mag(phiS))().primitiveField());
    if (controls.settling())
    {
        sumPhi += settlingWaveSum;
    }
    // (stepDt: this part of the time step, buoyancySubSteps.H)
    const scalar CoNum = 0.5*gMax(sumPhi/capacity)*stepDt;
    const label nSub = max(1, label(std::ceil(CoNum/controls.maxCourant())));
    const scalar dt = stepDt/nSub;

    // Faces the bounded-flux limiter touched in this step.
    label nLimitedFaces = 0;

    // Net proppant volume out through each patch in this step [m3].
    scalarField patchFlux(mesh.boundary().size(), 0);

    // Explicit residual R(C) = net particle outflow/capacity per cell (cell
    // values only: the update is followed by correctBoundaryConditions), and
    // its boundary flux.
    auto residual = [&](const volScalarField& Ck, const scalar weight)
    {
        surfaceScalarField phiC
        (
            fvc::flux(phiS, Ck, "div(phiS,C)")
        );
        tmp<surfaceScalarField> tphiSettling;
        if (controls.settling())
        {
            tphiSettling = settling.faceFlux(Ck, gDotSf);
            phiC += tphiSettling();
        }
        if (controls.boundedConvection())
        {
            // Each call is one forward-Euler step of size dt from Ck (every
            // SSP-RK3 stage is): limit toward upwind + the same settling flux.
            surfaceScalarField phiLow(phiS*upwindC.interpolate(Ck));
            if (controls.settling())
            {
                phiLow += tphiSettling();
            }
            nLimitedFaces +=
                limitFluxToBounds(phiC, phiLow, Ck, capacity, dt, CLower, CUpper);
        }
        // The slot's own patches only: they come first and alike on every
        // processor (processor patches differ per rank, and what crosses
        // them stays in the slot).
        forAll(patchFlux, patchi)
        {
            if (!isA<processorFvPatch>(mesh.boundary()[patchi]))
            {
                patchFlux[patchi] +=
                    weight*dt*gSum(phiC.boundaryField()[patchi]);
            }
        }
        scalarField R(mesh.nCells(), Zero);
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        forAll(own, facei)
        {
            R[own[facei]] += phiC[facei];
            R[nei[facei]] -= phiC[facei];
        }
        forAll(mesh.boundary(), patchi)
        {
            const labelUList& cells = mesh.boundary()[patchi].faceCells();
            const fvsPatchScalarField& pphi = phiC.boundaryField()[patchi];
            forAll(pphi, facei)
            {
                R[cells[facei]] += pphi[facei];
            }
        }
        R /= capacity;
        return R;
    };

    // C = a C0 + b (C - dt R(C)): forward Euler (a = 0, b = 1) and the SSP
    // Runge-Kutta stages, in place on the cell values.
    auto stage = [&]
    (
        const scalarField* C0,
        const scalar a,
        const scalar b,
        const scalar weight
    )
    {
        const scalarField R(residual(C, weight));
        scalarField& Ci = C.primitiveFieldRef();
        if (C0)
        {
            forAll(Ci, i) { Ci[i] = a*(*C0)[i] + b*(Ci[i] - dt*R[i]); }
        }
        else
        {
            forAll(Ci, i) { Ci[i] -= dt*R[i]; }
        }
        C.correctBoundaryConditions();
    };

    for (label sub = 0; sub < nSub; ++sub)
    {
        if (!controls.rungeKutta3())
        {
            stage(nullptr, 0, 1, 1.0);
            continue;
        }
        const scalarField C0(C.primitiveField());
        stage(&C0, 0, 1, 1.0/6.0);
        stage(&C0, 0.75, 0.25, 1.0/6.0);
        stage(&C0, 1.0/3.0, 2.0/3.0, 2.0/3.0);
    }

    forAll(patchFlux, patchi)
    {
        if (patchFlux[patchi] < 0)
        {
            proppantIn -= patchFlux[patchi];
        }
        else
        {
            proppantOut += patchFlux[patchi];
        }
    }

    Info<< "C: min " << gMin(C.primitiveField()) << " max "
        << gMax(C.primitiveField()) << " Courant " << CoNum
        << " sub-steps " << nSub;
    if (controls.boundedConvection())
    {
        Info<< " limited faces " << returnReduce(nLimitedFaces, sumOp<label>());
    }
    Info<< endl;
}
