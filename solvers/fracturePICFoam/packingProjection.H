// Packing projection: after the parcels moved, no cell stays past close
// packing.
//
// Why: sand cannot pack past alphaPacked; in a real bank the contacts stop the
// grains and the excess stays in the free space above or beside. The particle
// stress and the packing barrier only act on velocities, explicitly, one step
// late: in the dense bottom rows of a bank the settling current, the drag and
// the parcel discreteness still filled cells to 1.06-1.48 (paper case, Re
// 1000). This step enforces the constraint on positions instead, as the
// packing "projection" of MP-PIC and the particle shifting of coarse-grained
// DEM do: every cell above alphaPacked + tolerance hands whole parcels, the
// ones nearest the receiving face, across one face into a neighbour, until it
// is at alphaPacked. The receiver is, in this order: the cell above (against
// gravity) with free space, the side neighbour with most free space, the cell
// below with free space, or, when no neighbour has room, the cell above anyway
// (it passes the excess on upwards in the next sweep, so a packed column
// lifts its excess to its top). Parcels are moved, never changed: the mass is
// kept exactly. A moved parcel keeps its velocity except for any component
// back into the cell it left (an inelastic contact with the packed cell).
// Moves stay on this processor (faces to a processor patch are not used).
if (projection.active)
{
    typedef basicKinematicMPPICCloud::parcelType parcelType;

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& V = mesh.V();
    const vectorField& C = mesh.C();
    const vectorField& Cf = mesh.Cf();
    const vectorField& Sf = mesh.Sf();
    const scalarField& magSf = mesh.magSf();
    const vector up(-g.value()/max(mag(g.value()), VSMALL));
    const scalar packed = projection.alphaPacked;

    // Particle volume of each cell; the parcels of each cell are listed only
    // in the steps where some cell is past the limit (most steps have none).
    scalarField volP(mesh.nCells(), Zero);
    for (const parcelType& p : kinematicCloud)
    {
        volP[p.cell()] += p.nParticle()*p.volume();
    }
    const scalar thetaBefore = gMax(volP/V);
    auto isDonor = [&](const label celli)
    {
        return volP[celli] > (packed + projection.tolerance)*V[celli];
    };
    // The lists are built by the same test that picks the donors (a test on
    // thetaBefore instead missed a cell at the limit to round-off, and the
    // sweep then read the empty list: a segfault with parcelsPerCell 20).
    List<DynamicList<parcelType*>> cellParcels;
    forAll(volP, celli)
    {
        if (isDonor(celli))
        {
            cellParcels.setSize(mesh.nCells());
            for (parcelType& p : kinematicCloud)
            {
                cellParcels[p.cell()].append(&p);
            }
            break;
        }
    }

    label nMoved = 0;
    label sweep = 0;
    for (; sweep < projection.maxSweeps; ++sweep)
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

        for (const label celli : donors)
        {
            const cell& faces = mesh.cells()[celli];
            while
            (
                volP[celli] > packed*V[celli]
             && cellParcels[celli].size()
            )
            {
                // Receiving face
                label bestFace = -1;
                scalar bestScore = -GREAT;
                for (const label facei : faces)
                {
                    if (!mesh.isInternalFace(facei))
                    {
                        continue;
                    }
                    const label nb = own[facei] == celli ? nei[facei] : own[facei];
                    const vector n
                    (
                        (own[facei] == celli ? 1 : -1)*Sf[facei]/magSf[facei]
                    );
                    const scalar freeFrac = packed - volP[nb]/V[nb];
                    // with room: up 11, sides 10, down 9 (ties: most room);
                    // without room: up 1, sides 0, down -1 (ties: least full)
                    const scalar score =
                        (freeFrac > 0 ? 10 : 0) + (n & up) + 1e-3*freeFrac;
                    if (score > bestScore)
                    {
                        bestScore = score;
                        bestFace = facei;
                    }
                }
                if (bestFace < 0)
                {
                    break;
                }
                const label nb =
                    own[bestFace] == celli ? nei[bestFace] : own[bestFace];
                const vector n
                (
                    (own[bestFace] == celli ? 1 : -1)*Sf[bestFace]/magSf[bestFace]
                );

                // The parcel nearest that face
                DynamicList<parcelType*>& list = cellParcels[celli];
                label pick = 0;
                scalar nearest = GREAT;
                forAll(list, i)
                {
                    const scalar dist = (Cf[bestFace] - list[i]->position()) & n;
                    if (dist < nearest)
                    {
                        nearest = dist;
                        pick = i;
                    }
                }
                parcelType& p = *list[pick];

                // Across the face, as far into the neighbour as it was from the
                // face (at least 5 %, at most half of the neighbour's depth)
                const scalar depth = 2*((C[nb] - Cf[bestFace]) & n);
                const scalar dist = max(nearest, 0);
                const scalar beyond = min(max(dist, 0.05*depth), 0.5*depth);
                p.track((dist + beyond)*n, 0);
                p.U() -= min(p.U() & n, 0)*n;

                const scalar vp = p.nParticle()*p.volume();
                list[pick] = list.last();
                list.remove();
                volP[celli] -= vp;
                cellParcels[p.cell()].append(&p);
                volP[p.cell()] += vp;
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
}
