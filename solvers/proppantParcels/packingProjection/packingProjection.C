/*---------------------------------------------------------------------------*\
    proppant-harness: the packing projection (see packingProjection.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "packingProjection.H"
#include "slotAperture.H"
#include "PstreamReduceOps.H"
#include "PstreamBuffers.H"
#include "processorPolyPatch.H"
#include "syncTools.H"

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
Foam::packingProjection<CloudType>::outbox::outbox(const polyMesh& mesh)
:
    parcels(mesh.globalData()[Pstream::myProcNo()].size()),
    patches(parcels.size()),
    distances(parcels.size()),
    slotOfProc(Pstream::nProcs(), -1)
{
    forAll(mesh.globalData()[Pstream::myProcNo()], i)
    {
        slotOfProc[mesh.globalData()[Pstream::myProcNo()][i]] = i;
    }
}


template<class CloudType>
Foam::label Foam::packingProjection<CloudType>::receivingFace
(
    const fvMesh& mesh,
    const label celli,
    const scalarField& volP,
    const scalarField& nbrTheta
) const
{
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const scalarField& V = slotAperture::New(mesh).gapVolume();

    // The score ranks the faces: with room up 11, sides 10, down 9 (ties:
    // most room); without room up 1, sides 0, down -1 (ties: least full).
    label best = -1;
    scalar bestScore = -GREAT;
    for (const label facei : mesh.cells()[celli])
    {
        scalar theta;
        if (mesh.isInternalFace(facei))
        {
            const label nb = own[facei] == celli ? nei[facei] : own[facei];
            theta = volP[nb]/V[nb];
        }
        else if (isA<processorPolyPatch>(pbm[pbm.whichPatch(facei)]))
        {
            theta = nbrTheta[facei - mesh.nInternalFaces()];
        }
        else
        {
            continue;
        }
        const vector n
        (
            (own[facei] == celli ? 1 : -1)*normalised(mesh.faceAreas()[facei])
        );
        const scalar room = alphaPacked_ - theta;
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
bool Foam::packingProjection<CloudType>::handOver
(
    CloudType& cloud,
    const label celli,
    const label facei,
    List<DynamicList<parcelType*>>& cellParcels,
    scalarField& volP,
    scalarField& nbrTheta,
    const scalarField& nbrV,
    outbox& out
) const
{
    const fvMesh& mesh = cloud.mesh();
    const bool outward = mesh.owner()[facei] == celli;
    // (the polyMesh's face geometry: fvMesh's Sf and Cf hold internal faces only)
    const vector n((outward ? 1 : -1)*normalised(mesh.faceAreas()[facei]));
    const point& faceCentre = mesh.faceCentres()[facei];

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
    const scalar parcelVolume = p.nParticle()*p.volume();
    donated[pick] = donated.last();
    donated.remove();
    volP[celli] -= parcelVolume;

    // Across the face, as far into the neighbour as it was from the face (at
    // least 5 %, at most half of the neighbour's depth: across a processor
    // face the depth is taken as this cell's), and without the velocity back
    // into the packed cell
    const label beyond =
        !mesh.isInternalFace(facei) ? celli
      : outward ? mesh.neighbour()[facei] : mesh.owner()[facei];
    const scalar depth = 2*mag((mesh.C()[beyond] - faceCentre) & n);
    const scalar before = max(nearest, 0);
    const scalar after = min(max(before, 0.05*depth), 0.5*depth);
    p.U() -= min(p.U() & n, 0)*n;
    if (mesh.isInternalFace(facei))
    {
        p.track((before + after)*n, 0);
    }
    else
    {
        // Onto the processor face (a little past it, so that the tracking
        // surely ends there), then into the outbox
        p.track((before + 0.01*depth)*n, 0);
        const label patchi = p.onBoundaryFace() ? p.patch() : -1;
        if
        (
            patchi >= 0
         && isA<processorPolyPatch>(mesh.boundaryMesh()[patchi])
        )
        {
            const label to = out.slotOfProc
            [
                refCast<const processorPolyPatch>
                (
                    mesh.boundaryMesh()[patchi]
                ).neighbProcNo()
            ];
            const label bFacei = p.face() - mesh.nInternalFaces();
            nbrTheta[bFacei] += parcelVolume/nbrV[bFacei];
            out.patches[to].append
            (
                mesh.globalData().processorPatchNeighbours()[patchi]
            );
            out.distances[to].append(after);
            p.prepareForParallelTransfer();
            out.parcels[to].append
            (
                static_cast<IDLList<parcelType>&>(cloud).remove(&p)
            );
            return true;
        }
    }

    // The parcel now belongs to the cell it reached (normally the neighbour)
    const label reached = p.cell();
    cellParcels[reached].append(&p);
    volP[reached] += parcelVolume;
    return reached != celli;
}


template<class CloudType>
Foam::label Foam::packingProjection<CloudType>::exchange
(
    CloudType& cloud,
    outbox& out,
    List<DynamicList<parcelType*>>& cellParcels,
    scalarField& volP
) const
{
    const fvMesh& mesh = cloud.mesh();
    const labelList& neighbours = mesh.globalData()[Pstream::myProcNo()];
    const labelList& procPatches = mesh.globalData().processorPatches();

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(neighbours, i)
    {
        if (out.parcels[i].size())
        {
            UOPstream os(neighbours[i], buffers);
            os << out.patches[i] << out.distances[i] << out.parcels[i];
        }
        out.parcels[i].clear();
        out.patches[i].clear();
        out.distances[i].clear();
    }
    labelList bytes(Pstream::nProcs());
    buffers.finishedSends(bytes);

    label nReceived = 0;
    particle::trackingData td(cloud);
    for (const label proci : neighbours)
    {
        if (!bytes[proci])
        {
            continue;
        }
        UIPstream is(proci, buffers);
        const labelList patches(is);
        const scalarList distances(is);
        IDLList<parcelType> arrived(is, typename parcelType::iNew(mesh));

        label k = 0;
        while (arrived.size())
        {
            parcelType* pPtr = arrived.removeHead();
            parcelType& p = *pPtr;
            const label patchi = procPatches[patches[k]];
            const scalar distance = distances[k++];
            p.correctAfterParallelTransfer(patchi, td);

            // Into the cell behind the face
            const label facei = p.face();
            p.track(-distance*normalised(mesh.faceAreas()[facei]), 0);
            cloud.addParticle(pPtr);
            cellParcels[p.cell()].append(pPtr);
            volP[p.cell()] += p.nParticle()*p.volume();
            ++nReceived;
        }
    }
    return nReceived;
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
    // Every rank lists them when any rank has a donor: parcels may arrive.
    bool anyDonor = false;
    forAll(volP, celli)
    {
        if (isDonor(celli))
        {
            anyDonor = true;
            break;
        }
    }
    if (!returnReduce(anyDonor, orOp<bool>()))
    {
        return 0;
    }
    List<DynamicList<parcelType*>> cellParcels(mesh.nCells());
    for (parcelType& p : cloud)
    {
        cellParcels[p.cell()].append(&p);
    }
    outbox out(mesh);
    scalarField nbrTheta(mesh.nBoundaryFaces(), Zero);
    scalarField nbrV(mesh.nBoundaryFaces(), Zero);
    if (Pstream::parRun())
    {
        syncTools::swapBoundaryCellList(mesh, V, nbrV);
    }

    label nMoved = 0;
    label nCrossed = 0;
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
        if (Pstream::parRun())
        {
            scalarField theta(volP/V);
            syncTools::swapBoundaryCellList(mesh, theta, nbrTheta);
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
                const label facei =
                    receivingFace(mesh, celli, volP, nbrTheta);
                if (facei < 0)
                {
                    break;
                }
                // (a parcel that could not leave, e.g. stopped by a wall
                // short of a processor face, ends this donor's turn)
                if
                (
                    !handOver
                    (
                        cloud, celli, facei, cellParcels, volP, nbrTheta, nbrV,
                        out
                    )
                )
                {
                    break;
                }
                ++nMoved;
            }
        }
        if (Pstream::parRun())
        {
            nCrossed += exchange(cloud, out, cellParcels, volP);
        }
    }

    reduce(nMoved, sumOp<label>());
    if (nMoved > 0)
    {
        Info<< "Packing projection: " << nMoved << " parcels moved in " << sweep
            << " sweeps, largest particle fraction " << thetaBefore << " -> "
            << gMax(volP/V);
        if (Pstream::parRun())
        {
            Info<< " (" << returnReduce(nCrossed, sumOp<label>())
                << " of them across processor faces)";
        }
        Info<< endl;
    }
    return nMoved;
}


// ************************************************************************* //
