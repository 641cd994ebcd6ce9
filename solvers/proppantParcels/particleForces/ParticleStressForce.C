/*---------------------------------------------------------------------------*\
    proppant-harness: particle force particleStress (see
    ParticleStressForce.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ParticleStressForce.H"
#include "packingRamp.H"
#include "fvcGrad.H"
#include "zeroGradientFvPatchFields.H"

template<class CloudType>
Foam::ParticleStressForce<CloudType>::ParticleStressForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    alphaPacked_(this->coeffs().template get<scalar>("alphaPacked")),
    pSolid_(this->coeffs().template get<scalar>("pSolid")),
    beta_(this->coeffs().template get<scalar>("beta")),
    eps_(this->coeffs().template get<scalar>("eps")),
    maxCellFraction_(this->coeffs().template get<scalar>("maxCellFraction")),
    onsetWidth_(this->coeffs().template getOrDefault<scalar>("onsetWidth", 0)),
    fractionName_
    (
        this->coeffs().template getOrDefault<word>("fraction", "particleFraction")
    ),
    rhoCloud_(owner.constProps().rho0()),
    delta_(mesh.nCells(), 0),
    gradTau_(mesh.nCells(), Zero),
    inverseBulkDensity_(mesh.nCells(), 0),
    snGradTau_(mesh.nFaces(), 0),
    maxAcceleration_(mesh.nCells(), 0),
    stressed_(mesh.nCells(), false)
{
    // Cell size over the solved directions (a 2D mesh is one cell thick).
    const Vector<label>& geomD = mesh.geometricD();
    scalar thickness = 1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (geomD[d] < 0) { thickness *= mesh.bounds().span()[d]; }
    }
    const scalar nD = mesh.nGeometricD();
    forAll(delta_, celli)
    {
        delta_[celli] = pow(mesh.V()[celli]/thickness, 1/nD);
    }
    if
    (
        !(
            alphaPacked_ > 0 && alphaPacked_ < 1 && pSolid_ >= 0 && eps_ > 0
         && onsetWidth_ >= 0 && onsetWidth_ < alphaPacked_
        )
    )
    {
        FatalIOErrorInFunction(this->coeffs())
            << "particleStress needs 0 < alphaPacked < 1, pSolid >= 0, eps > 0"
            << " and 0 <= onsetWidth < alphaPacked, got alphaPacked "
            << alphaPacked_ << ", pSolid " << pSolid_ << ", eps " << eps_
            << ", onsetWidth " << onsetWidth_
            << exit(FatalIOError);
    }
}


template<class CloudType>
Foam::ParticleStressForce<CloudType>::ParticleStressForce
(
    const ParticleStressForce& ps
)
:
    ParticleForce<CloudType>(ps),
    alphaPacked_(ps.alphaPacked_),
    pSolid_(ps.pSolid_),
    beta_(ps.beta_),
    eps_(ps.eps_),
    maxCellFraction_(ps.maxCellFraction_),
    onsetWidth_(ps.onsetWidth_),
    fractionName_(ps.fractionName_),
    rhoCloud_(ps.rhoCloud_),
    delta_(ps.delta_),
    gradTau_(ps.gradTau_),
    inverseBulkDensity_(ps.inverseBulkDensity_),
    snGradTau_(ps.snGradTau_),
    maxAcceleration_(ps.maxAcceleration_),
    stressed_(ps.stressed_)
{}


template<class CloudType>
Foam::scalar Foam::ParticleStressForce<CloudType>::tau(const scalar alpha) const
{
    // Past alpha = 1 (an over-filled cell) the eps branch would divide by zero or
    // change sign; keep it positive: the capped acceleration bounds the effect.
    const scalar a = max(alpha, 0);
    const scalar onset =
        onsetWidth_ > 0 ? packingRamp(a, alphaPacked_, onsetWidth_) : 1;
    if (onset <= 0)
    {
        return 0;
    }
    return
        onset*pSolid_*pow(a, beta_)
       /max(alphaPacked_ - a, eps_*max(1 - a, eps_));
}


template<class CloudType>
void Foam::ParticleStressForce<CloudType>::cacheFields(const bool store)
{
    if (!store)
    {
        return;
    }
    const fvMesh& mesh = this->mesh();
    const volScalarField& theta =
        lookupParticleFraction(mesh, fractionName_, typeName);

    volScalarField tauP
    (
        IOobject("particleStress:tau", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("zero", dimPressure, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(tauP, celli)
    {
        tauP[celli] = tau(theta[celli]);
    }
    tauP.correctBoundaryConditions();

    gradTau_ = fvc::grad(tauP)().primitiveField();

    const scalar dt = mesh.time().deltaTValue();
    const scalar rhoP = rhoCloud_;
    forAll(theta, celli)
    {
        inverseBulkDensity_[celli] = 1/(max(theta[celli], SMALL)*rhoP);
        maxAcceleration_[celli] = maxCellFraction_*delta_[celli]/sqr(dt);
    }

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& deltaCoeffs = mesh.deltaCoeffs().primitiveField();
    snGradTau_ = 0;
    forAll(own, facei)
    {
        snGradTau_[facei] = (tauP[nei[facei]] - tauP[own[facei]])*deltaCoeffs[facei];
    }
    forAll(tauP.boundaryField(), patchi)
    {
        const fvPatchScalarField& tp = tauP.boundaryField()[patchi];
        if (tp.coupled())
        {
            const scalarField sn(tp.snGrad(tp.patch().deltaCoeffs()));
            const label start = tp.patch().start();
            forAll(sn, i)
            {
                snGradTau_[start + i] = sn[i];
            }
        }
    }

    // The cells where the force can be non-zero: a stress gradient in the
    // cell or across one of its faces (elsewhere it is exactly zero)
    forAll(stressed_, celli)
    {
        stressed_[celli] = gradTau_[celli] != vector::zero;
    }
    forAll(snGradTau_, facei)
    {
        if (snGradTau_[facei] != 0)
        {
            stressed_[mesh.faceOwner()[facei]] = true;
            if (facei < mesh.nInternalFaces())
            {
                stressed_[nei[facei]] = true;
            }
        }
    }
}


template<class CloudType>
Foam::forceSuSp Foam::ParticleStressForce<CloudType>::calcNonCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    forceSuSp value(Zero);
    const label celli = p.cell();
    if (!stressed_[celli])
    {
        return value;  // the suspension away from any bank: no stress
    }
    const fvMesh& mesh = this->mesh();
    const vector& G = gradTau_[celli];
    const point& C = mesh.C()[celli];
    const vector x(p.position() - C);

    vector grad(G);
    for (const label facei : mesh.cells()[celli])
    {
        const bool internal = mesh.isInternalFace(facei);
        if (!internal && snGradTau_[facei] == 0)
        {
            continue;  // walls, empty sides: no stress flux to blend towards
        }
        // Outward normal and the normal gradient along it
        const scalar sign = (internal && mesh.owner()[facei] != celli) ? -1 : 1;
        // (from the mesh's face arrays: Sf()[facei] and Cf()[facei] would
        // read past the internal faces at a coupled patch)
        const vector& S = mesh.faceAreas()[facei];
        const vector n(sign*S/mag(S));
        const scalar reach = (mesh.faceCentres()[facei] - C) & n;
        const scalar w = reach > SMALL ? max(x & n, 0)/reach : 0;
        grad += min(w, 1)*(sign*snGradTau_[facei] - (G & n))*n;
    }

    vector a(-grad*inverseBulkDensity_[celli]);
    if (p.rho() != rhoCloud_)
    {
        a *= rhoCloud_/p.rho();  // a proppant class's own density
    }
    const scalar aMax = maxAcceleration_[celli];
    if (mag(a) > aMax)
    {
        a *= aMax/mag(a);
    }
    value.Su() = mass*a;
    return value;
}


// ************************************************************************* //
