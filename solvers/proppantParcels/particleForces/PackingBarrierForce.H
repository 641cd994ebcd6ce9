/*---------------------------------------------------------------------------*\
    proppant-harness: particle force of fracturePICFoam's parcels.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::PackingBarrierForce

Description
    Guard against over-packing, the Lagrangian counterpart of the concentration
    method's packing cut-off (settling switched off at close packing).

    Close to packing, parcels are in lasting contact: a parcel cannot move into
    a cell whose particle fraction is at close packing, so a bank builds cell by
    cell from the bottom and its cells cannot be filled past packing from their
    neighbours (parcels in a packed cell still move where their neighbours are
    free: a packed cell needs support, and its top can be eroded by the flow).
    Without this, one cell can jump from 0.64 to 0.96-1.2 in one step, after
    which OpenFOAM's implicit packing correction spins forever in particle
    tracking (the silent MPPICFoam hang).

    Each step (cacheFields) the particle fraction theta (the mesh's field
    `fraction`, default particleFraction: the one fracturePICFoam's fluid
    sees) gives, per cell,
    h = ramp(theta), the cubic smooth step from 0 at alphaPacked - width to 1
    at alphaPacked. For a parcel with velocity u, the force sets the
    velocity the step starts from so that the velocity it ends with,
    u_new = (u' + dt a)/(1 + dt b) (OpenFOAM's Euler parcel integration, with
    a the coupled acceleration towards the fluid from the cloud's own drag and
    pressure-gradient forces plus every other non-coupled force: gravity, the
    particle stress, the wall damping), has no component into a packed
    neighbour:
        u' = u,  u' -= h_n max(u'.n + dt a.n, 0) n   face by face (n outward, h_n the
    neighbour's ramp; face by face, as a cell between two packed neighbours
    must block both). Without the dt a terms the implicit drag would carry the
    parcel straight on into the packed cell with the slurry current.
    Non-coupled and explicit: Su = m (u' - u)/dt; its momentum goes to the bank
    and the walls, not to the fluid.

    OpenFOAM moves a parcel with the velocity its last sub-step ended with
    and only then evaluates the forces. With one sub-step a step (maxCo 1)
    that is the velocity of the last step, made free of motion into the
    cells packed then; cells that packed since (the top of a growing bed)
    were entered with it, a whole step's travel, and a settled bed in a
    closed column went unstable in 0.3 s (cells 0.54-0.66 where four
    sub-steps keep 0.599). So each step, once the ramp is rebuilt, the same
    face-by-face removal u -= h_n max(u.n, 0) n is applied to the velocity
    every parcel starts the step with: the contact stops the grain before it
    moves, as it would have in a sub-step of its own.

    With wallContact on, a wall face (a patch of type wall) blocks the same
    way (h = 1) a parcel whose centre lies within its radius of the face: a
    grain that touches the wall rests on it. Without that a parcel on the
    bottom only bounced (rebound, e = 1) and fell back: its mean velocity
    into the wall, and so the part of its weight its drag handed to the fluid
    instead of the wall, grew with the tracking sub-step (one step from the
    same state of the laboratory slot: 13 % more downward drag on the fluid
    with one sub-step a step than with ten, nearly all from the parcels within
    2.6 mm of the bottom), and the slurry front ran ahead with it.

Usage (kinematicCloudProperties, subModels.particleForces)
    packingBarrier { alphaPacked 0.6; width 0.05; wallContact on; }
    (optional: fraction particleFraction;, the default; wallContact off, the
    default, leaves the walls to the patch interaction alone)

\*---------------------------------------------------------------------------*/

#ifndef PackingBarrierForce_H
#define PackingBarrierForce_H

#include "ParticleForce.H"
#include "volFields.H"
#include "particleFractionLookup.H"

namespace Foam
{

template<class CloudType>
class PackingBarrierForce
:
    public ParticleForce<CloudType>
{
    const scalar alphaPacked_;
    const scalar width_;

    //- Name of the particle fraction field on the mesh
    const word fractionName_;

    //- Per cell ramp of the particle fraction, and per boundary face the ramp
    //  of the cell across a coupled (processor) patch, rebuilt each step
    scalarField hold_;
    scalarField holdAcross_;

    //- Whether a parcel touching a wall face rests on it (wallContact)
    const bool wallContact_;

    //- Per boundary face: on a wall patch; per cell: has such a face
    boolList wallFace_;
    boolList wallCell_;

    //- Mark the wall faces and their cells (wallContact only)
    void markWalls();

    //- Whether a parcel centred at x touches face facei of its cell, a wall
    //  face: its centre within radius of the face's plane
    bool touchesWall(const point& x, const scalar radius, const label facei) const;

    scalar ramp(const scalar theta) const;

    //- How much face facei of celli blocks a parcel of the given radius
    //  centred at x: the ramp of the cell across, or 1 for a wall face it
    //  touches (nearWall: celli has a wall face and wallContact is on)
    scalar blocking
    (
        const label celli,
        const label facei,
        const bool nearWall,
        const point& x,
        const scalar radius
    ) const;

    //- Outward unit normal of face facei seen from celli
    vector outwardNormal(const label celli, const label facei) const;

    //- Remove from every parcel's velocity its component into a blocking
    //  face of its cell, before the step moves the parcels with it
    void stopAtBlockedFaces();

public:

    TypeName("packingBarrier");

    PackingBarrierForce
    (
        CloudType& owner,
        const fvMesh& mesh,
        const dictionary& dict
    );

    PackingBarrierForce(const PackingBarrierForce& pb);

    virtual autoPtr<ParticleForce<CloudType>> clone() const
    {
        return autoPtr<ParticleForce<CloudType>>
        (
            new PackingBarrierForce<CloudType>(*this)
        );
    }

    virtual ~PackingBarrierForce() = default;

    virtual void cacheFields(const bool store);

    virtual forceSuSp calcNonCoupled
    (
        const typename CloudType::parcelType& p,
        const typename CloudType::parcelType::trackingData& td,
        const scalar dt,
        const scalar mass,
        const scalar Re,
        const scalar muc
    ) const;
};

} // End namespace Foam

#ifdef NoRepository
    #include "PackingBarrierForce.C"
#endif

#endif
