/*---------------------------------------------------------------------------*\
    proppant-harness: the packing projection (see packingProjection.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "packingProjection.H"
#include "slotAperture.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::packingProjection<CloudType>::packingProjection
(
    const dictionary& dict,
    const vector& g
)
:
    active_(dict.getOrDefault<Switch>("active", false)),
    alphaPacked_(active_ ? dict.get<scalar>("alphaPacked") : scalar(1)),
    tolerance_(active_ ? dict.get<scalar>("tolerance") : scalar(0)),
    maxSweeps_(active_ ? dict.get<label>("maxSweeps") : label(0)),
    up_(-g/max(mag(g), VSMALL))
{
    if
    (
        active_
     && !(alphaPacked_ > 0 && alphaPacked_ < 1 && tolerance_ >= 0
       && maxSweeps_ > 0)
    )
    {
        FatalIOErrorInFunction(dict)
            << "packingProjection needs 0 < alphaPacked < 1, tolerance >= 0, "
            << "maxSweeps > 0" << exit(FatalIOError);
    }
    Info<< "Packing projection: " << (active_ ? "on" : "off");
    if (active_)
    {
        Info<< ", cells above " << alphaPacked_ + tolerance_
            << " are brought back to " << alphaPacked_;
    }
    Info<< nl << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::packingProjection<CloudType>::receivingFace
(
    const fvMesh& mesh,
    const label celli,
    const scalarField& volP
) const
{
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& V = slotAperture::New(mesh).gapVolume();

    // The score ranks the faces: with room up 11, sides 10, down 9 (ties:
    // most room); without room up 1, sides 0, down -1 (ties: least full).
    label best = -1;
    scalar bestScore = -GREAT;
    for (const label facei : mesh.cells()[celli])
    {
        if (!mesh.isInternalFace(facei))
        {
            continue;
        }
        const bool outward = own[facei] == celli;
        const label nb = outward ? nei[facei] : own[facei];
        const vector n
        (
            (outward ? 1 : -1)*mesh.Sf()[facei]/mesh.magSf()[facei]
        );
        const scalar room = alphaPacked_ - volP[nb]/V[nb];
        const scalar score = (room > 0 ? 10 : 0) + (n & up_) + 1e-3*room;
        if (score > bestScore)
        {
            bestScore = score;
            best = facei;
        }
    }
    return best;
}


template<class CloudType>
void Foam::packingProjection<CloudType>::handOver
(
    const fvMesh& mesh,
    const label celli,
    const label facei,
    List<DynamicList<parcelType*>>& cellParcels,
    scalarField& volP
) const
{
    const bool outward = mesh.owner()[facei] == celli;
    const label nb = outward ? mesh.neighbour()[facei] : mesh.owner()[facei];
    const vector n((outward ? 1 : -1)*mesh.Sf()[facei]/mesh.magSf()[facei]);
    const point& faceCentre = mesh.Cf()[facei];

    // The parcel nearest the face
    DynamicList<parcelType*>& donated = cellParcels[celli];
    label pick = 0;
    scalar nearest = GREAT;
    forAll(donated, i)
    {
        const scalar distance = (faceCentre - donated[i]->position()) & n;
        if (distance < nearest)
        {
            nearest = distance;
            pick = i;
        }
    }
    parcelType& p = *donated[pick];

    // Across the face, as far into the neighbour as it was from the face (at
    // least 5 %, at most half of the neighbour's depth), and without the
    // velocity back into the packed cell
    const scalar depth = 2*((mesh.C()[nb] - faceCentre) & n);
    const scalar before = max(nearest, 0);
    const scalar after = min(max(before, 0.05*depth), 0.5*depth);
    p.track((before + after)*n, 0);
    p.U() -= min(p.U() & n, 0)*n;

    // The parcel now belongs to the cell it reached (normally nb)
    const scalar parcelVolume = p.nParticle()*p.volume();
    donated[pick] = donated.last();
    donated.remove();
    volP[celli] -= parcelVolume;
    cellParcels[p.cell()].append(&p);
    volP[p.cell()] += parcelVolume;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::packingProjection<CloudType>::apply(CloudType& cloud) const
{
    if (!active_)
    {
        return 0;
    }
    const fvMesh& mesh = cloud.mesh();
    const scalarField& V = slotAperture::New(mesh).gapVolume();

    // Particle volume of each cell
    scalarField volP(mesh.nCells(), Zero);
    for (const parcelType& p : cloud)
    {
        volP[p.cell()] += p.nParticle()*p.volume();
    }
    const scalar thetaBefore = gMax(volP/V);
    auto isDonor = [&](const label celli)
    {
        return volP[celli] > (alphaPacked_ + tolerance_)*V[celli];
    };

    // The parcels of each cell, listed only in the steps where some cell is a
    // donor (most steps have none), by the same test that picks the donors (a
    // test on thetaBefore instead missed a cell at the limit to round-off,
    // and the sweep then read an empty list: a segfault with parcelsPerCell
    // 20).
    List<DynamicList<parcelType*>> cellParcels;
    forAll(volP, celli)
    {
        if (isDonor(celli))
        {
            cellParcels.setSize(mesh.nCells());
            for (parcelType& p : cloud)
            {
                cellParcels[p.cell()].append(&p);
            }
            break;
        }
    }

    label nMoved = 0;
    label sweep = 0;
    for (; sweep < maxSweeps_; ++sweep)
    {
        DynamicList<label> donors;
        forAll(volP, celli)
        {
            if (isDonor(celli))
            {
                donors.append(celli);
            }
        }
        if (returnReduce(donors.empty(), andOp<bool>()))
        {
            break;
        }

        // Each donor gives until it is at alphaPacked (or has no parcel or
        // no internal face left)
        for (const label celli : donors)
        {
            while
            (
                volP[celli] > alphaPacked_*V[celli]
             && cellParcels[celli].size()
            )
            {
                const label facei = receivingFace(mesh, celli, volP);
                if (facei < 0)
                {
                    break;
                }
                handOver(mesh, celli, facei, cellParcels, volP);
                ++nMoved;
            }
        }
    }

    reduce(nMoved, sumOp<label>());
    if (nMoved > 0)
    {
        Info<< "Packing projection: " << nMoved << " parcels moved in " << sweep
            << " sweeps, largest particle fraction " << thetaBefore << " -> "
            << gMax(volP/V) << endl;
    }
    return nMoved;
}


// ************************************************************************* //
