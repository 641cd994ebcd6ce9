// proppant-harness, concentrationTransportFoam: the concentration update.
// SPDX-License-Identifier: GPL-3.0-or-later

// Concentration (Eq. 2): d(C w)/dt + div(C w u_p) = 0, with the particle flux
// = C phiS (scheme div(phiS,C)) + the Godunov Kynch settling flux.
// Explicit, sub-cycled on Courant (OpenFOAM's cell sense, 0.5 sum|phi| dt/V,
// settling waves included; maxCourant, 0.6 by default, bounds each
// forward-Euler stage, at most 0.5 for a TVD scheme without the limiter,
// concentrationControls::stageCourant): forward Euler (TVD for TVD schemes)
// or an SSP Runge-Kutta scheme (sspRungeKutta.H: RK3, SSPRK43), which WENO5
// needs. With boundedConvection (auto: on for WENO5) every stage's flux is
// limited toward first-order upwind so that the stage, a forward-Euler step,
// stays within the global bounds [CLower, CUpper] (boundedFluxLimiter.H); the
// Runge-Kutta stages are convex combinations of such steps, so the step stays
// within them too. The upwind step the limiter falls back to is bounded for
// a stage Courant number <= 1.
// With proppant classes every class's field is advanced so, side by side:
// its own settling flux (multiClassSettling), one limiting factor per face
// for all of them and their total (limitFluxesToBounds); C is their sum.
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
    // maxCourant bounds each forward-Euler stage (sspRungeKutta.H)
    const sspRungeKutta integrator(controls.timeIntegration());
    const label nSub = max
    (
        1,
        label(std::ceil(CoNum/integrator.stepCourant(controls.stageCourant())))
    );
    const scalar dt = stepDt/nSub;

    // Faces the bounded-flux limiter touched in this step.
    label nLimitedFaces = 0;

    // Net proppant volume out through each patch in this step [m3].
    // The slot's own patches only: they come first and alike on every
    // processor (processor patches differ per rank, and what crosses them
    // stays in the slot).
    label nSlotPatches = 0;
    while
    (
        nSlotPatches < mesh.boundary().size()
     && !isA<processorFvPatch>(mesh.boundary()[nSlotPatches])
    )
    {
        ++nSlotPatches;
    }
    scalarField patchFlux(nSlotPatches, 0);

    // Explicit residuals R = net particle outflow/capacity per cell of every
    // transported field (C, or each proppant class's: cell values only, the
    // update is followed by correctBoundaryConditions), from the fluxes of
    // the current stage values; their boundary flux into patchFlux.
    const label nFields = transported.size();
    const bool bounded = controls.boundedConvection();
    // Each field's face fluxes: the scheme's (phiC) and, for the limiter,
    // first-order upwind's (phiLow), both with the settling flux; allocated
    // once a step and overwritten by every stage.
    PtrList<surfaceScalarField> phiC(nFields);
    PtrList<surfaceScalarField> phiLow(bounded ? nFields : 0);
    forAll(transported, i)
    {
        const dimensionedScalar zeroFlux
        (
            "0", phiS.dimensions()*transported[i].dimensions(), Zero
        );
        auto io = [&](const word& name)
        {
            return IOobject
            (
                name + '.' + transported[i].name(), runTime.timeName(), mesh,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            );
        };
        phiC.set(i, new surfaceScalarField(io("phiC"), mesh, zeroFlux));
        if (bounded)
        {
            phiLow.set(i, new surfaceScalarField(io("phiLow"), mesh, zeroFlux));
        }
    }
    // h: the stage's forward-Euler step, weight: its share of the step's
    // net change (sspRungeKutta.H)
    auto residuals = [&](const scalar h, const scalar weight)
    {
        addProfiling(CEqnFlux, "concentrationTransport::CEqn::flux");
        forAll(transported, i)
        {
            convectiveFluxes
            (
                CInterpolation(), phiS, transported[i], phiC[i],
                bounded ? &phiLow[i] : nullptr
            );
        }
        endProfiling(CEqnFlux);
        addProfiling(CEqnSettling, "concentrationTransport::CEqn::settling");
        if (controls.settling())
        {
            if (classSettling)
            {
                const PtrList<surfaceScalarField> phiSettling
                (
                    classSettling->faceFluxes(transported, gDotSf)
                );
                forAll(phiC, i)
                {
                    phiC[i] += phiSettling[i];
                    if (bounded)
                    {
                        phiLow[i] += phiSettling[i];
                    }
                }
            }
            else
            {
                settling.addFaceFlux
                (
                    C, gDotSf, phiC[0], bounded ? &phiLow[0] : nullptr
                );
            }
        }
        endProfiling(CEqnSettling);
        addProfiling(CEqnLimiter, "concentrationTransport::CEqn::limiter");
        if (bounded)
        {
            // Each call is one forward-Euler step of size h from the stage
            // values (every SSP Runge-Kutta stage is): limit toward upwind +
            // the same settling flux.
            nLimitedFaces +=
                classSettling
              ? limitFluxesToBounds
                (
                    phiC, phiLow, transported, C, capacity, h, CLower, CUpper
                )
              : limitFluxToBounds
                (
                    phiC[0], phiLow[0], C, capacity, h, CLower, CUpper
                );
        }
        endProfiling(CEqnLimiter);
        addProfiling(CEqnResidual, "concentrationTransport::CEqn::residual");
        List<scalarField> R(nFields);
        forAll(phiC, i)
        {
            // This rank's part: the sum over the ranks is taken once a
            // step, not once a stage.
            forAll(patchFlux, patchi)
            {
                patchFlux[patchi] +=
                    weight*dt*sum(phiC[i].boundaryField()[patchi]);
            }
            R[i].setSize(mesh.nCells(), Zero);
            scalarField& Ri = R[i];
            const labelUList& own = mesh.owner();
            const labelUList& nei = mesh.neighbour();
            forAll(own, facei)
            {
                Ri[own[facei]] += phiC[i][facei];
                Ri[nei[facei]] -= phiC[i][facei];
            }
            forAll(mesh.boundary(), patchi)
            {
                const labelUList& cells = mesh.boundary()[patchi].faceCells();
                const fvsPatchScalarField& pphi = phiC[i].boundaryField()[patchi];
                forAll(pphi, facei)
                {
                    Ri[cells[facei]] += pphi[facei];
                }
            }
            Ri /= capacity;
        }
        return R;
    };

    // C = a C0 + b (C - c dt R(C)) for every transported field, in place on
    // the cell values (sspRungeKutta.H); then the classes' total.
    auto stage = [&](const List<scalarField>& C0, const sspStage& st)
    {
        const scalar h = st.c*dt;
        const List<scalarField> R(residuals(h, st.w));
        forAll(transported, k)
        {
            const scalarField& Rk = R[k];
            scalarField& Ci = transported[k].primitiveFieldRef();
            if (st.a != 0)
            {
                const scalarField& C0k = C0[k];
                forAll(Ci, i) { Ci[i] = st.a*C0k[i] + st.b*(Ci[i] - h*Rk[i]); }
            }
            else
            {
                forAll(Ci, i) { Ci[i] = st.b*(Ci[i] - h*Rk[i]); }
            }
            transported[k].correctBoundaryConditions();
        }
        if (classSettling)
        {
            #include "sumClasses.H"
        }
    };

    List<scalarField> C0(nFields);
    for (label sub = 0; sub < nSub; ++sub)
    {
        if (integrator.needsStartValue())
        {
            forAll(transported, k)
            {
                C0[k] = transported[k].primitiveField();
            }
        }
        for (label k = 0; k < integrator.size(); ++k)
        {
            stage(C0, integrator[k]);
        }
    }

    Pstream::listCombineGather(patchFlux, plusEqOp<scalar>());
    Pstream::listCombineScatter(patchFlux);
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
