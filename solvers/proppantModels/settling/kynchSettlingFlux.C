/*---------------------------------------------------------------------------*\
    proppant-harness: the Kynch settling flux (see kynchSettlingFlux.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "kynchSettlingFlux.H"
#include "coupledFvPatchField.H"

Foam::kynchSettlingFlux::kynchSettlingFlux
(
    const proppantClosures& closures,
    const label nTable
)
:
    closures_(closures),
    nTable_(nTable),
    dC_(closures.closePacking()/(nTable - 1)),
    table_(nTable),
    Cpeak_(0),
    Fpeak_(0)
{
    forAll(table_, i)
    {
        table_[i] = exactF(i*dC_);
        if (table_[i] > Fpeak_)
        {
            Fpeak_ = table_[i];
            Cpeak_ = i*dC_;
        }
    }
}


Foam::scalar Foam::kynchSettlingFlux::exactF(const scalar C) const
{
    if (C <= 0 || C >= closures_.closePacking())
    {
        return 0;
    }
    return C*(1 - C)*closures_.settlingSpeed(C);
}


Foam::scalar Foam::kynchSettlingFlux::F(const scalar C) const
{
    if (C <= 0 || C >= closures_.closePacking())
    {
        return 0;
    }
    const scalar s = C/dC_;
    const label i = min(label(s), nTable_ - 2);
    const scalar t = s - i;
    return (1 - t)*table_[i] + t*table_[i + 1];
}


Foam::scalar Foam::kynchSettlingFlux::godunov
(
    const scalar Cup,
    const scalar Cdown
) const
{
    return godunov(Cup, Cdown, F(Cup), F(Cdown));
}


Foam::scalar Foam::kynchSettlingFlux::godunov
(
    const scalar Cup,
    const scalar Cdown,
    const scalar Fup,
    const scalar Fdown
) const
{
    if (Cup <= Cdown)
    {
        return min(Fup, Fdown);
    }
    if (Cdown <= Cpeak_ && Cpeak_ <= Cup)
    {
        return Fpeak_;
    }
    return max(Fup, Fdown);
}


Foam::scalar Foam::kynchSettlingFlux::maxWaveSpeed() const
{
    scalar s = 0;
    for (label i = 0; i < nTable_ - 1; ++i)
    {
        s = max(s, mag(table_[i + 1] - table_[i])/dC_);
    }
    return s;
}


void Foam::kynchSettlingFlux::addFaceFlux
(
    const volScalarField& C,
    const surfaceScalarField& gDotSf,
    surfaceScalarField& flux,
    surfaceScalarField* otherFlux
) const
{
    const fvMesh& mesh = C.mesh();
    scalarField& fluxI = flux.primitiveFieldRef();
    surfaceScalarField::Boundary& fluxB = flux.boundaryFieldRef();
    scalarField* otherI = otherFlux ? &otherFlux->primitiveFieldRef() : nullptr;
    surfaceScalarField::Boundary* otherB =
        otherFlux ? &otherFlux->boundaryFieldRef() : nullptr;

    // F per cell once; Godunov needs F and C of the two cells of a face.
    const scalarField& Ci = C.primitiveField();
    scalarField Fcell(Ci.size());
    forAll(Ci, celli)
    {
        Fcell[celli] = F(Ci[celli]);
    }

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& gDotSfI = gDotSf.primitiveField();
    forAll(own, facei)
    {
        const scalar gs = gDotSfI[facei];
        if (gs == 0)
        {
            continue;  // face parallel to gravity: no settling flux
        }
        const label o = own[facei];
        const label n = nei[facei];
        // gs > 0: Sf points down, so the owner is the upper cell.
        const scalar value =
            gs > 0
          ? gs*godunov(Ci[o], Ci[n], Fcell[o], Fcell[n])
          : gs*godunov(Ci[n], Ci[o], Fcell[n], Fcell[o]);
        fluxI[facei] += value;
        if (otherI)
        {
            (*otherI)[facei] += value;
        }
    }

    // Only coupled patches carry a settling flux: the slot's own walls,
    // inlets and outlets are closed to it.
    forAll(C.boundaryField(), patchi)
    {
        const fvPatchScalarField& Cp = C.boundaryField()[patchi];
        if (!Cp.coupled())
        {
            continue;
        }
        const scalarField Cin(Cp.patchInternalField());
        const scalarField Cout(Cp.patchNeighbourField());
        const fvsPatchScalarField& gsp = gDotSf.boundaryField()[patchi];
        forAll(gsp, facei)
        {
            const scalar gs = gsp[facei];
            const scalar value =
                gs > 0
              ? gs*godunov(Cin[facei], Cout[facei])
              : gs*godunov(Cout[facei], Cin[facei]);
            fluxB[patchi][facei] += value;
            if (otherB)
            {
                (*otherB)[patchi][facei] += value;
            }
        }
    }
}


// ************************************************************************* //
