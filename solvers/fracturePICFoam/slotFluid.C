/*---------------------------------------------------------------------------*\
    proppant-harness: the carrier fluid of fracturePICFoam (see slotFluid.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "slotFluid.H"
#include "fracturePICControls.H"
#include "proppantClosures.H"
#include "slotAperture.H"
#include "faceToCellReconstruction.H"
#include "fvCFD.H"
#include "constrainHbyA.H"
#include "constrainPressure.H"
#include "zeroGradientFvPatchFields.H"

namespace
{

// A field the case gives at the start time and the run writes
Foam::IOobject startField(const Foam::word& name, const Foam::fvMesh& mesh)
{
    return Foam::IOobject
    (
        name, mesh.time().timeName(), mesh,
        Foam::IOobject::MUST_READ, Foam::IOobject::AUTO_WRITE
    );
}

// A field the run computes and writes
Foam::IOobject outputField(const Foam::word& name, const Foam::fvMesh& mesh)
{
    return Foam::IOobject
    (
        name, mesh.time().timeName(), mesh,
        Foam::IOobject::NO_READ, Foam::IOobject::AUTO_WRITE
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slotFluid::slotFluid
(
    const fvMesh& mesh,
    pimpleControl& pimple,
    const proppantClosures& closures,
    const fracturePICControls& controls
)
:
    mesh_(mesh),
    pimple_(pimple),
    closures_(closures),
    controls_(controls),
    slot_(slotAperture::New(mesh)),
    reconstruct_(faceToCellReconstruction::New(mesh)),
    rhoFluid_("rhoFluid", dimDensity, closures.rhoFluid()),
    nuFluid_("nuFluid", dimViscosity, closures.muFluid()/closures.rhoFluid()),
    U_(startField("U", mesh), mesh),
    p_(startField("p", mesh), mesh),
    phi_
    (
        IOobject
        (
            "phi", mesh.time().timeName(), mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        fvc::flux(U_)
    ),
    pRefCell_(0),
    pRefValue_(0),
    rho_(IOobject("rho", mesh.time().timeName(), mesh), mesh, rhoFluid_),
    mu_
    (
        IOobject("mu", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("mu", dimDynamicViscosity, closures.muFluid())
    ),
    alphaFluid_
    (
        IOobject
        (
            "alpha.fluid", mesh.time().timeName(), mesh,
            IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("one", dimless, 1),
        zeroGradientFvPatchScalarField::typeName
    ),
    alphaParticle_(outputField("alphaP", mesh), 1 - alphaFluid_),
    fluidVolume_("fluidVolume", alphaFluid_*slot_.ratio()),
    alphaFluidFace_
    (
        "alphaFluidFace", fvc::interpolate(alphaFluid_)*slot_.ratioFace()
    ),
    alphaPhi_("alphaPhi", alphaFluidFace_*phi_),
    Kwall_
    (
        outputField("Kwall", mesh),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, Zero)
    ),
    thetaMax_(0),
    parcelForce_
    (
        IOobject("cloudVolSUSu", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector("zero", dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    )
{
    Info<< "Fluid: U (fluid velocity) and p (kinematic net pressure, the"
        << " hydrostatic part removed) from time " << mesh.time().timeName()
        << nl << endl;
    setRefCell(p_, pimple_.dict(), pRefCell_, pRefValue_);
    mesh.setFluxRequired(p_.name());
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::volScalarField& Foam::slotFluid::fluidVolume() const
{
    return slot_.uniform() ? alphaFluid_ : fluidVolume_;
}


void Foam::slotFluid::solvePressure
(
    const volVectorField& HbyA,
    const surfaceScalarField& phiHbyA
)
{
    // With the face flux phi = phiHbyA - rAU_f grad(p).Sf, Eq. 10 becomes a
    // Poisson equation for p; its right side is how fast the fluid volume of
    // each cell would change with phiHbyA alone, plus what leaks off.
    const volScalarField fluidVolumeRate
    (
        fvc::ddt(fluidVolume()) + fvc::div(alphaFluidFace_*phiHbyA)
      + controls_.leakOffRate()*slot_.ratio()
    );
    fvScalarMatrix pEqn
    (
        fvm::laplacian(alphaFluidFace_*rAUf_()*slot_.ratioFace(), p_)
     == fluidVolumeRate
    );
    pEqn.setReference(pRefCell_, pRefValue_);
    pEqn.solve(mesh_.solver(p_.select(pimple_.finalInnerIter())));

    if (!pimple_.finalNonOrthogonalIter())
    {
        return;
    }

    // The pressure-gradient part of the flux, per unit fluid fraction: the
    // fluid flux phi is conservative by construction, and the cell velocity
    // follows from the momentum equation with the new pressure gradient and
    // the parcels' explicit force, both reconstructed from face values.
    const surfaceScalarField pressureFlux(pEqn.flux()/alphaFluidFace_);
    phi_ = phiHbyA - pressureFlux;
    U_ = HbyA + rAU_()*reconstruct_((parcelForceFlux_() - pressureFlux)/rAUf_());
    U_.correctBoundaryConditions();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slotFluid::setPhaseFraction(const volScalarField& particleFraction)
{
    // The fluid equations need fluid to act on: where the parcels over-pack
    // a cell for a step, alpha_f stays at minFluidFraction.
    alphaParticle_ = min(particleFraction, 1 - controls_.minFluidFraction());
    alphaFluid_ = 1 - alphaParticle_;
    alphaFluid_.correctBoundaryConditions();
    fluidVolume_ = alphaFluid_*slot_.ratio();

    // What Eq. 10's div(alpha_f r u_f) and Eq. 11's convection carry
    alphaFluidFace_ = fvc::interpolate(alphaFluid_)*slot_.ratioFace();
    alphaPhi_ = alphaFluidFace_*phi_;
}


void Foam::slotFluid::updatePhaseFraction
(
    const volScalarField& particleFraction,
    const scalar thetaMax
)
{
    // The balance file reports the largest raw cell fraction; the log says
    // where the cap acts on the fraction the fluid sees.
    thetaMax_ = thetaMax;
    const scalar fractionMax = gMax(particleFraction.primitiveField());
    const scalar cap = 1 - controls_.minFluidFraction();
    if (fractionMax > cap)
    {
        const label worst = findMax(particleFraction.primitiveField());
        Info<< "Warning: particle volume fraction " << fractionMax
            << " capped at " << cap;
        if (worst >= 0 && particleFraction[worst] == fractionMax)
        {
            Info<< " (cell " << worst << " at " << mesh_.C()[worst] << ")";
        }
        Info<< endl;
    }

    setPhaseFraction(particleFraction);

    // f_wall = 12 mu(alpha_p)/(rho_f w^2) u_f: Poiseuille flow between the
    // fracture faces, with the slurry viscosity of the local particle
    // fraction (Barree-Conway); off, the slot is an open channel.
    // Beyond the laminar range (wallFrictionLaw dean) the friction grows with
    // the gap Reynolds number rho_f |u_f| w / mu of the last step's velocity.
    if (controls_.wallFriction())
    {
        const volScalarField mu(closures_.viscosity(alphaParticle_));
        const volScalarField w(slot_.ratio()*controls_.aperture());
        Kwall_ = mu/(rhoFluid_*sqr(w))*12;
        if (closures_.flowDependentFriction())
        {
            Kwall_ *= closures_.frictionRatio(rhoFluid_*mag(U_)*w/mu);
        }
    }
}


void Foam::slotFluid::setParcelSource(tmp<fvVectorMatrix> SU)
{
    // The cloud gives its momentum source as a matrix: the implicit drag
    // coefficient stays in it (parcelDrag_), the rest moves to a cell force
    // that reaches the fluid as a face flux, consistently with the pressure
    // gradient.
    parcelDrag_.reset(new fvVectorMatrix(SU));
    parcelForce_.primitiveFieldRef() = -parcelDrag_().source()/mesh_.V();
    parcelForce_.correctBoundaryConditions();
    parcelDrag_().source() = Zero;
}


void Foam::slotFluid::predictMomentum()
{
    const volScalarField& alphaF = fluidVolume();

    // Eq. 11, term by term. Inertia of the fluid in its volume fraction:
    // d(alpha_f u_f)/dt + div(alpha_f phi u_f) ...
    UEqn_.reset(new fvVectorMatrix(fvm::ddt(alphaF, U_) + fvm::div(alphaPhi_, U_)));
    fvVectorMatrix& UEqn = UEqn_();

    // ... less u_f times the continuity residual, so that a change of alpha_f
    // alone does not accelerate the fluid
    UEqn -= fvm::Sp(fvc::ddt(alphaF) + fvc::div(alphaPhi_), U_);

    // In-plane viscous stress of the fluid phase, alpha_f nu (grad u_f + its
    // transpose - 2/3 div u_f I): the Laplacian implicit, the rest explicit
    UEqn -= fvm::laplacian(alphaF*nuFluid_, U_);
    UEqn -= fvc::div(alphaF*nuFluid_*dev2(T(fvc::grad(U_))));

    // Wall friction alpha_f Kwall u_f, implicit: in a bank mu(alpha_p) rises
    // to maxViscosityRatio mu_f, and Kwall dt far above 1 (Kwall = 48 1/s in
    // clear fluid at 100 cP, w = 5 mm)
    UEqn += fvm::Sp(alphaF*Kwall_, U_);

    // The parcels' drag on the fluid, implicit part
    UEqn -= (1.0/rhoFluid_)*parcelDrag_();

    UEqn.relax();

    rAU_.reset(new volScalarField(1.0/UEqn.A()));
    rAUf_.reset(new surfaceScalarField("rAUf", fvc::interpolate(rAU_())));

    // The parcels' explicit force, as the flux it drives through 1/A
    parcelForceFlux_.reset
    (
        new surfaceScalarField(fvc::flux(rAU_()*parcelForce_/rhoFluid_))
    );

    if (pimple_.momentumPredictor())
    {
        // Pressure gradient and parcel force from their face values
        solve
        (
            UEqn
         == reconstruct_
            (
                parcelForceFlux_()/rAUf_()
              - slot_.ratioFace()*fvc::snGrad(p_)*mesh_.magSf()
            )
        );
    }
}


void Foam::slotFluid::correctPressure()
{
    // The velocity the momentum equation gives without the pressure
    // gradient, H/A (its fixed-value patches kept at U's values), ...
    const volVectorField HbyA(constrainHbyA(rAU_()*UEqn_().H(), U_, p_));

    // ... its flux, corrected towards the last step's conservative flux (the
    // time derivative acts on alpha_f u_f, hence the alpha_f), ...
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphaFluidFace_*rAUf_()*fvc::ddtCorr(U_, phi_)
    );

    // ... balanced when the pressure level is free (no fixed-pressure
    // patch), plus the parcels' explicit force
    if (p_.needReference())
    {
        adjustPhi(phiHbyA, U_, p_);
    }
    phiHbyA += parcelForceFlux_();

    // Fixed-flux pressure patches take the gradient that carries phiHbyA
    const surfaceScalarField pressureCoeff(rAUf_()*slot_.ratioFace());
    constrainPressure(p_, U_, phiHbyA, pressureCoeff);

    while (pimple_.correctNonOrthogonal())
    {
        solvePressure(HbyA, phiHbyA);
    }
}


void Foam::slotFluid::correctVelocity()
{
    // At a fixed-velocity inlet the pressure-gradient flux through the inlet
    // face is zero, so the momentum-equation cell velocity there sees half
    // the friction gradient (0.13 instead of 0.2 m/s in a clear slot at
    // 100 cP) and would brake the injected parcels: take the cell velocity
    // of the face fluxes instead.
    U_ = reconstruct_(phi_);
    U_.correctBoundaryConditions();
}


// ************************************************************************* //
