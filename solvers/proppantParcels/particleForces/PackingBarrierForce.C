/*---------------------------------------------------------------------------*\
    proppant-harness: particle force packingBarrier (see
    PackingBarrierForce.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PackingBarrierForce.H"
#include "packingRamp.H"
#include "wallPolyPatch.H"
#include "otherForces.H"

template<class CloudType>
Foam::scalar Foam::PackingBarrierForce<CloudType>::ramp(const scalar theta) const
{
    return packingRamp(theta, alphaPacked_, width_);
}


template<class CloudType>
Foam::PackingBarrierForce<CloudType>::PackingBarrierForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    alphaPacked_(this->coeffs().template get<scalar>("alphaPacked")),
    width_(this->coeffs().template get<scalar>("width")),
    fractionName_
    (
        this->coeffs().template getOrDefault<word>("fraction", "particleFraction")
    ),
    hold_(mesh.nCells(), 0),
    holdAcross_(mesh.nBoundaryFaces(), 0),
    wallContact_(this->coeffs().template getOrDefault<Switch>("wallContact", false)),
    wallFace_(mesh.nBoundaryFaces(), false),
    wallCell_(mesh.nCells(), false)
{
    markWalls();
    if (!(alphaPacked_ > 0 && alphaPacked_ < 1 && width_ > 0 && width_ < alphaPacked_))
    {
        FatalIOErrorInFunction(this->coeffs())
            << "packingBarrier needs 0 < width < alphaPacked < 1, got alphaPacked "
            << alphaPacked_ << ", width " << width_ << exit(FatalIOError);
    }
}


template<class CloudType>
Foam::PackingBarrierForce<CloudType>::PackingBarrierForce
(
    const PackingBarrierForce& pb
)
:
    ParticleForce<CloudType>(pb),
    alphaPacked_(pb.alphaPacked_),
    width_(pb.width_),
    fractionName_(pb.fractionName_),
    hold_(pb.hold_),
    holdAcross_(pb.holdAcross_),
    wallContact_(pb.wallContact_),
    wallFace_(pb.wallFace_),
    wallCell_(pb.wallCell_)
{}


template<class CloudType>
void Foam::PackingBarrierForce<CloudType>::markWalls()
{
    if (!wallContact_)
    {
        return;
    }
    const fvMesh& mesh = this->mesh();
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(pp))
        {
            continue;
        }
        forAll(pp, i)
        {
            wallFace_[pp.start() + i - mesh.nInternalFaces()] = true;
            wallCell_[pp.faceCells()[i]] = true;
        }
    }
}


template<class CloudType>
bool Foam::PackingBarrierForce<CloudType>::touchesWall
(
    const point& x,
    const scalar radius,
    const label facei
) const
{
    const fvMesh& mesh = this->mesh();
    if (mesh.isInternalFace(facei) || !wallFace_[facei - mesh.nInternalFaces()])
    {
        return false;
    }
    // Distance of the parcel's centre from the face's plane (the outward
    // normal of a boundary face points out of the domain)
    const vector& S = mesh.faceAreas()[facei];
    return ((mesh.faceCentres()[facei] - x) & (S/mag(S))) <= radius;
}


template<class CloudType>
void Foam::PackingBarrierForce<CloudType>::cacheFields(const bool store)
{
    if (!store)
    {
        return;
    }
    const fvMesh& mesh = this->mesh();
    const volScalarField& theta =
        lookupParticleFraction(mesh, fractionName_, typeName);

    forAll(hold_, celli)
    {
        hold_[celli] = ramp(theta[celli]);
    }
    holdAcross_ = 0;
    forAll(theta.boundaryField(), patchi)
    {
        const fvPatchScalarField& tp = theta.boundaryField()[patchi];
        if (!tp.coupled())
        {
            continue;
        }
        const scalarField thetaNbr(tp.patchNeighbourField());
        const label offset = tp.patch().start() - mesh.nInternalFaces();
        forAll(thetaNbr, i)
        {
            holdAcross_[offset + i] = ramp(thetaNbr[i]);
        }
    }
}


template<class CloudType>
Foam::forceSuSp Foam::PackingBarrierForce<CloudType>::calcNonCoupled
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
    if (dt <= 0)
    {
        return value;
    }
    const fvMesh& mesh = this->mesh();
    const label celli = p.cell();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const cell& faces = mesh.cells()[celli];

    // Ramp of the packing across each face of this cell (0 where free); read
    // twice rather than stored: a list per call was a heap allocation for
    // every parcel of every step, most of them far from any packed cell
    auto across = [&](const label facei)
    {
        return
            mesh.isInternalFace(facei)
          ? hold_[own[facei] == celli ? nei[facei] : own[facei]]
          : holdAcross_[facei - mesh.nInternalFaces()];
    };
    // A wall the parcel touches blocks as a packed neighbour does
    const bool nearWall = wallContact_ && wallCell_[celli];
    const point x(nearWall ? p.position() : point::zero);
    const scalar radius = 0.5*p.d();
    scalar hMax = 0;
    for (const label facei : faces)
    {
        hMax = max(hMax, across(facei));
        if (nearWall && hMax < 1 && touchesWall(x, radius, facei))
        {
            hMax = 1;
        }
    }
    if (hMax <= 0)
    {
        return value;
    }

    // The step integrates U_new = (U' + dt a)/(1 + dt b), with a the coupled
    // (drag, pressure-gradient) acceleration towards the fluid plus gravity:
    // choose U' so that U_new has no component into a packed face.
    // ... plus every other non-coupled force (gravity, particle stress, wall
    // damping): the stress in particular pushes parcels out of dense cells.
    scalar b = 0;
    const vector a
    (
        otherForcesAcceleration
        (
            this->owner(), p, td, dt, mass, Re, muc,
            [this](const ParticleForce<CloudType>& f) { return &f == this; },
            b
        )
    );

    const vector U(p.U());
    vector Unew(U);
    for (const label facei : faces)
    {
        const scalar h =
            (nearWall && touchesWall(x, radius, facei)) ? 1 : across(facei);
        if (h <= 0)
        {
            continue;
        }
        // Outward normal of the face seen from this cell (from the mesh's
        // face areas: Sf()[facei] would read past the internal faces)
        const vector& S = mesh.faceAreas()[facei];
        vector n(S/mag(S));
        if (mesh.isInternalFace(facei) && own[facei] != celli)
        {
            n = -n;
        }
        Unew -= h*max((Unew & n) + dt*(a & n), 0)*n;
    }

    value.Su() = mass*(Unew - U)/dt;
    return value;
}


// ************************************************************************* //
