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
    stopAtBlockedFaces();
}


template<class CloudType>
Foam::scalar Foam::PackingBarrierForce<CloudType>::blocking
(
    const label celli,
    const label facei,
    const bool nearWall,
    const point& x,
    const scalar radius
) const
{
    const fvMesh& mesh = this->mesh();
    if (mesh.isInternalFace(facei))
    {
        const label own = mesh.owner()[facei];
        return hold_[own == celli ? mesh.neighbour()[facei] : own];
    }
    if (nearWall && touchesWall(x, radius, facei))
    {
        return 1;
    }
    return holdAcross_[facei - mesh.nInternalFaces()];
}


template<class CloudType>
Foam::vector Foam::PackingBarrierForce<CloudType>::outwardNormal
(
    const label celli,
    const label facei
) const
{
    // From the mesh's face areas: Sf()[facei] would read past the internal
    // faces
    const fvMesh& mesh = this->mesh();
    const vector& S = mesh.faceAreas()[facei];
    const vector n(S/mag(S));
    return
        mesh.isInternalFace(facei) && mesh.owner()[facei] != celli ? -n : n;
}


template<class CloudType>
void Foam::PackingBarrierForce<CloudType>::stopAtBlockedFaces()
{
    const fvMesh& mesh = this->mesh();
    const cellList& cells = mesh.cells();

    // Per cell, its faces that can block: the outward normal, the ramp across
    // (1 for a wall face, which blocks only a parcel touching it) and the
    // wall face's label (-1 otherwise); most cells have none
    labelList first(mesh.nCells() + 1);
    DynamicList<vector> normal(mesh.nCells());
    DynamicList<scalar> ramp(mesh.nCells());
    DynamicList<label> wallFace(mesh.nCells());
    forAll(cells, celli)
    {
        first[celli] = normal.size();
        for (const label facei : cells[celli])
        {
            const bool wall =
                wallContact_ && !mesh.isInternalFace(facei)
             && wallFace_[facei - mesh.nInternalFaces()];
            const scalar h =
                wall ? 1 : blocking(celli, facei, false, point::zero, 0);
            if (h > 0)
            {
                normal.append(outwardNormal(celli, facei));
                ramp.append(h);
                wallFace.append(wall ? facei : -1);
            }
        }
    }
    first[mesh.nCells()] = normal.size();
    if (normal.empty())
    {
        return;
    }

    for (auto& p : this->owner())
    {
        const label celli = p.cell();
        vector& U = p.U();
        for (label k = first[celli]; k < first[celli + 1]; ++k)
        {
            // Only a velocity into the face is changed: the parcel's position
            // (a wall touch) is needed for those alone
            const scalar Un = U & normal[k];
            if
            (
                Un > 0
             && (wallFace[k] < 0 || touchesWall(p.position(), 0.5*p.d(), wallFace[k]))
            )
            {
                U -= ramp[k]*Un*normal[k];
            }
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
    const label celli = p.cell();
    const cell& faces = this->mesh().cells()[celli];

    // A wall the parcel touches blocks as a packed neighbour does
    const bool nearWall = wallContact_ && wallCell_[celli];
    const point x(nearWall ? p.position() : point::zero);
    const scalar radius = 0.5*p.d();
    scalar hMax = 0;
    for (const label facei : faces)
    {
        hMax = max(hMax, blocking(celli, facei, nearWall, x, radius));
    }
    if (hMax <= 0)
    {
        return value;
    }

    // The step integrates U_new = (U' + dt a)/(1 + dt b), with a the coupled
    // (drag, pressure-gradient) acceleration towards the fluid plus every
    // other non-coupled force (gravity, particle stress, wall damping: the
    // stress in particular pushes parcels out of dense cells): choose U' so
    // that U_new has no component into a blocking face.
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
        const scalar h = blocking(celli, facei, nearWall, x, radius);
        if (h > 0)
        {
            const vector n(outwardNormal(celli, facei));
            Unew -= h*max((Unew & n) + dt*(a & n), 0)*n;
        }
    }

    value.Su() = mass*(Unew - U)/dt;
    return value;
}


// ************************************************************************* //
