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


Foam::tmp<Foam::surfaceScalarField> Foam::kynchSettlingFlux::faceFlux
(
    const volScalarField& C,
    const surfaceScalarField& gDotSf
) const
{
    const fvMesh& mesh = C.mesh();
    tmp<surfaceScalarField> tflux
    (
        new surfaceScalarField
        (
            IOobject("phiSettling", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar("zero", dimVolume/dimTime, Zero)
        )
    );
    surfaceScalarField& flux = tflux.ref();

    // F per cell once; Godunov needs F and C of the two cells of a face.
    scalarField Fcell(C.size());
    forAll(C, celli)
    {
        Fcell[celli] = F(C[celli]);
    }

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    forAll(own, facei)
    {
        const scalar gs = gDotSf[facei];
        if (gs == 0)
        {
            continue;  // face parallel to gravity: no settling flux
        }
        const label o = own[facei];
        const label n = nei[facei];
        // gs > 0: Sf points down, so the owner is the upper cell.
        flux[facei] =
            gs > 0
          ? gs*godunov(C[o], C[n], Fcell[o], Fcell[n])
          : gs*godunov(C[n], C[o], Fcell[n], Fcell[o]);
    }

    forAll(flux.boundaryField(), patchi)
    {
        fvsPatchScalarField& fp = flux.boundaryFieldRef()[patchi];
        const fvPatchScalarField& Cp = C.boundaryField()[patchi];
        if (!Cp.coupled())
        {
            fp = 0;
            continue;
        }
        const scalarField Cin(Cp.patchInternalField());
        const scalarField Cout(Cp.patchNeighbourField());
        const fvsPatchScalarField& gsp = gDotSf.boundaryField()[patchi];
        forAll(fp, facei)
        {
            const scalar gs = gsp[facei];
            fp[facei] =
                gs > 0
              ? gs*godunov(Cin[facei], Cout[facei])
              : gs*godunov(Cout[facei], Cin[facei]);
        }
    }
    return tflux;
}


// ************************************************************************* //
