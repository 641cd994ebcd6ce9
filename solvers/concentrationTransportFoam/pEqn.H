// Pressure Poisson equation (Eq. 9) for the slurry flux, buoyancy on faces:
//     div(phiS) = -w leakOffRate,
//     phiS = -M |Sf| snGrad(p_rgh) + phig,  phig = -M |Sf| g.x_f snGrad(rho).
{
    // Start from the solved pressures of the last steps, extrapolated.
    {
        const List<scalarField>& h = p_rghHistory;
        const label order = min(p_rghHistorySize - 1, pressureExtrapolationOrder);
        scalarField& pI = p_rgh.primitiveFieldRef();
        if (order == 1)
        {
            pI = 2*h[0] - h[1];
        }
        else if (order == 2)
        {
            pI = 3*h[0] - 3*h[1] + h[2];
        }
    }

    const surfaceScalarField Mf("mobility", apertureMobility/fvc::interpolate(mu));

    const surfaceScalarField phig
    (
        "phig", -Mf*ghf*fvc::snGrad(rho)*mesh.magSf()
    );

    // Inlet and walls (fixedFluxPressure): the p_rgh gradient that carries
    // the flux prescribed by the Us boundary condition.
    tmp<FieldField<fvsPatchField, scalar>> tsnGradB
    (
        phig.boundaryField()/(mesh.magSf().boundaryField()*Mf.boundaryField())
    );
    FieldField<fvsPatchField, scalar>& snGradB = tsnGradB.ref();
    forAll(snGradB, patchi)
    {
        const scalarField phiB
        (
            (Us.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi])
           *apertureRatioF.boundaryField()[patchi]
        );
        snGradB[patchi] -=
            phiB
           /(mesh.magSf().boundaryField()[patchi]*Mf.boundaryField()[patchi]);
    }
    setSnGrad<fixedFluxPressureFvPatchScalarField>
    (
        p_rgh.boundaryFieldRef(), snGradB
    );

    fvScalarMatrix pEqn
    (
        fvm::laplacian(Mf, p_rgh)
     ==
        fvc::div(phig)
      + dimensionedScalar("leakOffRate", dimless/dimTime, leakOffRate)
       *apertureRatio
    );
    pEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));
    // p_rgh (relTol) reduces the error of the extrapolated start by a fixed
    // factor, which is what keeps a fluid at rest at rest. A poor start
    // (initial fields, a sudden change) continues to p_rghFinal's tolerance;
    // otherwise a solve left above maxFinalResidual continues to it: in
    // near-static states a small absolute error drives a flow comparable
    // with the settling.
    const SolverPerformance<scalar> sp(pEqn.solve(mesh.solver(p_rgh.select(false))));
    if (sp.initialResidual() > fullSolveAboveResidual)
    {
        pEqn.solve(mesh.solver(p_rgh.select(true)));
    }
    else if (sp.finalResidual() > maxFinalResidual)
    {
        dictionary controls(mesh.solver(p_rgh.select(true)));
        controls.set("tolerance", maxFinalResidual);
        pEqn.solve(controls);
    }

    phiS = phig - pEqn.flux();

    for (label i = p_rghHistory.size() - 1; i > 0; --i)
    {
        p_rghHistory[i].transfer(p_rghHistory[i - 1]);
    }
    p_rghHistory[0] = p_rgh.primitiveField();
    p_rghHistorySize = min(p_rghHistorySize + 1, p_rghHistory.size());
}
