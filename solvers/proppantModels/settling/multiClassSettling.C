/*---------------------------------------------------------------------------*\
    proppant-harness: the settling of several proppant classes (see
    multiClassSettling.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "multiClassSettling.H"
#include "kynchSettlingFlux.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::multiClassSettling::multiClassSettling
(
    const proppantClosures& mixture,
    const dictionary& caseParameters
)
:
    mixture_(mixture),
    names_(),
    classes_(),
    maxWaveSpeed_(0),
    reynolds_(20001),
    lnQmin_(std::log(1e-10)),
    dlnQ_((std::log(1e8) - std::log(1e-10))/20000)
{
    forAll(reynolds_, i)
    {
        reynolds_[i] = std::log(reynoldsOf(std::exp(lnQmin_ + i*dlnQ_)));
    }
    const dictionary& dict = caseParameters.subDict("proppantClasses");
    names_ = dict.toc();
    if (names_.size() < 2)
    {
        FatalIOErrorInFunction(dict)
            << "proppantClasses: list two or more classes (one class is the"
            << " default proppant: dParticle and rhoParticle)"
            << exit(FatalIOError);
    }
    classes_.setSize(names_.size());
    forAll(names_, i)
    {
        classes_.set
        (
            i, new proppantClosures(mixture, dict.subDict(names_[i]))
        );
        const kynchSettlingFlux single(classes_[i], 1001);
        maxWaveSpeed_ = max(maxWaveSpeed_, single.maxWaveSpeed());
    }
    maxWaveSpeed_ *= waveSpeedFactor;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::multiClassSettling::reynoldsOf(const scalar Q)
{
    // Re CdRe(Re)/24 grows with Re and is at least Re (CdRe >= 24):
    // bisection on [0, Q]
    scalar lo = 0;
    scalar hi = Q;
    for (label iter = 0; iter < 200 && hi - lo > 1e-15*hi; ++iter)
    {
        const scalar Re = 0.5*(lo + hi);
        if (Re*proppantClosures::CdRe(Re)/24 > Q) { hi = Re; } else { lo = Re; }
    }
    return 0.5*(lo + hi);
}


Foam::scalar Foam::multiClassSettling::tabulatedReynolds(const scalar Q) const
{
    if (Q <= 0)
    {
        return 0;
    }
    const scalar x = (std::log(Q) - lnQmin_)/dlnQ_;
    if (x <= 0)
    {
        return Q;  // Stokes: CdRe = 24(1 + 0.15 Re^0.687) -> 24
    }
    const label last = reynolds_.size() - 1;
    if (x >= last)
    {
        return reynoldsOf(Q);
    }
    const label i = label(x);
    const scalar f = x - i;
    // linear in log Re (the table holds log Re)
    return std::exp((1 - f)*reynolds_[i] + f*reynolds_[i + 1]);
}


template<class Solve>
void Foam::multiClassSettling::slipsBy
(
    const UList<scalar>& Ci,
    UList<scalar>& v,
    const Solve& solve
) const
{
    scalar C = 0;
    scalar rhoSolids = 0;
    forAll(classes_, i)
    {
        C += Ci[i];
        rhoSolids += classes_[i].rhoParticle()*Ci[i];
    }
    const scalar alphaf = 1 - C;
    const scalar rhoSlurry = mixture_.rhoFluid()*alphaf + rhoSolids;
    forAll(classes_, i)
    {
        const proppantClosures& k = classes_[i];
        const scalar gPrime =
            (k.rhoParticle() - rhoSlurry)*k.gravity()/(k.rhoParticle()*alphaf);
        v[i] = gPrime >= 0 ? solve(k, C, gPrime) : -solve(k, C, -gPrime);
    }
}


void Foam::multiClassSettling::exactSlips
(
    const UList<scalar>& Ci,
    UList<scalar>& v
) const
{
    const scalar mu = mixture_.muFluid();
    slipsBy
    (
        Ci,
        v,
        [mu](const proppantClosures& k, scalar C, scalar gPrime)
        {
            return k.terminalSlip(C, mu, gPrime);
        }
    );
}


void Foam::multiClassSettling::slips
(
    const UList<scalar>& Ci,
    UList<scalar>& v
) const
{
    const scalar mu = mixture_.muFluid();
    const scalar rhoF = mixture_.rhoFluid();
    scalar C = 0;
    forAll(Ci, i) { C += Ci[i]; }
    const scalar alphaf = 1 - C;
    // (one pow per cell, not per class)
    const scalar hindrance = std::pow(alphaf, -mixture_.hinderedExponent());
    slipsBy
    (
        Ci,
        v,
        [&](const proppantClosures& k, scalar, scalar gPrime)
        {
            // Q = g' Re/v / (24 a): the balance in Re alone
            const scalar d = k.dParticle();
            const scalar a = 0.75*mu*hindrance/(k.rhoParticle()*d*d);
            const scalar ReOverV = alphaf*rhoF*d/mu;
            return tabulatedReynolds(gPrime*ReOverV/(24*a))/ReOverV;
        }
    );
}


void Foam::multiClassSettling::velocities
(
    const UList<scalar>& Ci,
    UList<scalar>& W
) const
{
    slips(Ci, W);
    scalar C = 0;
    scalar flux = 0;
    forAll(classes_, i)
    {
        C += Ci[i];
        flux += Ci[i]*W[i];
    }
    const scalar cutoff = mixture_.packingCutoff(C);
    forAll(classes_, i)
    {
        W[i] = (W[i] - flux)*cutoff;
    }
}


Foam::PtrList<Foam::surfaceScalarField>
Foam::multiClassSettling::faceFluxes
(
    const UPtrList<volScalarField>& C,
    const surfaceScalarField& gDotSf
) const
{
    const label n = size();
    const fvMesh& mesh = C[0].mesh();

    // W of every class in every cell (row per cell)
    const label nCells = mesh.nCells();
    scalarField Wcell(n*nCells);
    {
        scalarList Ci(n);
        scalarList W(n);
        for (label celli = 0; celli < nCells; ++celli)
        {
            forAll(Ci, i) { Ci[i] = C[i][celli]; }
            velocities(Ci, W);
            forAll(W, i) { Wcell[celli*n + i] = W[i]; }
        }
    }

    PtrList<surfaceScalarField> fluxes(n);
    forAll(fluxes, i)
    {
        fluxes.set
        (
            i,
            new surfaceScalarField
            (
                IOobject
                (
                    "phiSettling." + names_[i], mesh.time().timeName(), mesh
                ),
                mesh,
                dimensionedScalar("zero", dimVolume/dimTime, Zero)
            )
        );
    }

    // The monotone flux: C from upstream, the hindering from downstream
    auto flux = [](scalar gs, scalar Cup, scalar Cdown, scalar Wup, scalar Wdown)
    {
        return gs*(Cup*max(Wdown, scalar(0)) + Cdown*min(Wup, scalar(0)));
    };

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    forAll(own, facei)
    {
        const scalar gs = gDotSf[facei];
        if (gs == 0)
        {
            continue;  // face parallel to gravity: no settling flux
        }
        // gs > 0: Sf points down, so the owner is the upper cell.
        const label up = gs > 0 ? own[facei] : nei[facei];
        const label down = gs > 0 ? nei[facei] : own[facei];
        forAll(fluxes, i)
        {
            fluxes[i][facei] = flux
            (
                gs, C[i][up], C[i][down], Wcell[up*n + i], Wcell[down*n + i]
            );
        }
    }

    forAll(mesh.boundary(), patchi)
    {
        if (!C[0].boundaryField()[patchi].coupled())
        {
            continue;  // stays 0
        }
        const fvsPatchScalarField& gsp = gDotSf.boundaryField()[patchi];
        const labelUList& cells = mesh.boundary()[patchi].faceCells();
        // The neighbour cells' class concentrations, and their W
        List<scalarField> Cout(n);
        forAll(Cout, i)
        {
            Cout[i] = C[i].boundaryField()[patchi].patchNeighbourField();
        }
        scalarList Ci(n);
        scalarList Wout(n);
        forAll(gsp, facei)
        {
            const scalar gs = gsp[facei];
            if (gs == 0)
            {
                continue;
            }
            forAll(Ci, i) { Ci[i] = Cout[i][facei]; }
            velocities(Ci, Wout);
            const label celli = cells[facei];
            forAll(fluxes, i)
            {
                const scalar Cin = C[i][celli];
                const scalar Win = Wcell[celli*n + i];
                fluxes[i].boundaryFieldRef()[patchi][facei] =
                    gs > 0
                  ? flux(gs, Cin, Cout[i][facei], Win, Wout[i])
                  : flux(gs, Cout[i][facei], Cin, Wout[i], Win);
            }
        }
    }
    return fluxes;
}


Foam::tmp<Foam::volScalarField> Foam::multiClassSettling::meanSettlingSpeed
(
    const UPtrList<volScalarField>& C
) const
{
    const fvMesh& mesh = C[0].mesh();
    tmp<volScalarField> tspeed
    (
        new volScalarField
        (
            IOobject("classSettlingSpeed", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar("zero", dimVelocity, Zero)
        )
    );
    scalarField& speed = tspeed.ref().primitiveFieldRef();
    scalarList Ci(size());
    scalarList W(size());
    forAll(speed, celli)
    {
        scalar total = 0;
        forAll(Ci, i) { Ci[i] = C[i][celli]; total += Ci[i]; }
        velocities(Ci, W);
        scalar flux = 0;
        forAll(W, i) { flux += Ci[i]*W[i]; }
        speed[celli] = total > SMALL ? flux/total : 0;
    }
    return tspeed;
}


// ************************************************************************* //
