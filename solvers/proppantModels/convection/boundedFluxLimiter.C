/*---------------------------------------------------------------------------*\
    proppant-harness: global-bounds flux limiter (see boundedFluxLimiter.H).
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boundedFluxLimiter.H"
#include "calculatedFvPatchFields.H"

Foam::label Foam::limitFluxToBounds
(
    surfaceScalarField& phiHigh,
    const surfaceScalarField& phiLow,
    const volScalarField& C,
    const scalarField& capacity,
    const scalar dt,
    const scalar lower,
    const scalar upper
)
{
    const fvMesh& mesh = C.mesh();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const label nCells = mesh.nCells();

    // Net low-order outflow, and the anti-diffusive in- and outflows, per cell
    // (divided by the capacity once per cell, below).
    scalarField lowOut(nCells, 0);
    scalarField Pplus(nCells, 0);
    scalarField Pminus(nCells, 0);

    const scalarField& phiLI = phiLow.primitiveField();
    scalarField& phiHI = phiHigh.primitiveFieldRef();
    forAll(phiHI, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        lowOut[P] += phiLI[facei];
        lowOut[N] -= phiLI[facei];
        // A > 0 takes from P and gives to N (without branches: the sign
        // of A is as good as random where the limiter matters)
        const scalar A = phiHI[facei] - phiLI[facei];
        const scalar give = max(A, scalar(0));
        const scalar take = min(A, scalar(0));
        Pminus[P] -= give;
        Pplus[N] += give;
        Pplus[P] -= take;
        Pminus[N] += take;
    }
    forAll(mesh.boundary(), patchi)
    {
        const labelUList& faceCells = mesh.boundary()[patchi].faceCells();
        const scalarField& phiLP = phiLow.boundaryField()[patchi];
        const scalarField& phiHP = phiHigh.boundaryField()[patchi];
        forAll(phiLP, i)
        {
            const label P = faceCells[i];
            lowOut[P] += phiLP[i];
            const scalar A = phiHP[i] - phiLP[i];
            if (A > 0)
            {
                Pminus[P] -= A;
            }
            else
            {
                Pplus[P] -= A;
            }
        }
    }

    // R+ and R- as fields, so that coupled patches see the neighbour's.
    volScalarField Rplus
    (
        IOobject("Rplus", mesh.time().timeName(), mesh, IOobject::NO_READ,
                 IOobject::NO_WRITE, false),
        mesh,
        dimensionedScalar("one", dimless, 1.0),
        calculatedFvPatchScalarField::typeName
    );
    volScalarField Rminus("Rminus", Rplus);

    const scalarField& C0 = C.primitiveField();
    scalarField& Rp = Rplus.primitiveFieldRef();
    scalarField& Rm = Rminus.primitiveFieldRef();
    forAll(Rp, celli)
    {
        const scalar dtByCapacity = dt/capacity[celli];
        const scalar CL = C0[celli] - dtByCapacity*lowOut[celli];
        const scalar Qplus = max(upper - CL, 0);
        const scalar Qminus = min(lower - CL, 0);
        const scalar Pp = dtByCapacity*Pplus[celli];
        const scalar Pm = dtByCapacity*Pminus[celli];
        Rp[celli] = Pp > VSMALL ? min(1, Qplus/Pp) : 1;
        Rm[celli] = Pm < -VSMALL ? min(1, Qminus/Pm) : 1;
    }
    Rplus.correctBoundaryConditions();
    Rminus.correctBoundaryConditions();

    // Count only faces whose cut changes C by more than 1e-12 (round-off
    // anti-diffusion in clear fluid is cut too, harmlessly).
    label nLimited = 0;
    auto significant = [&](const scalar theta, const scalar A, const label P)
    {
        return (1 - theta)*mag(A)*dt > 1e-12*capacity[P];
    };
    forAll(phiHI, facei)
    {
        const label P = own[facei];
        const label N = nei[facei];
        const scalar A = phiHI[facei] - phiLI[facei];
        const scalar theta = A > 0 ? min(Rm[P], Rp[N]) : min(Rp[P], Rm[N]);
        if (theta < 1)
        {
            nLimited += significant(theta, A, P);
            phiHI[facei] = phiLI[facei] + theta*A;
        }
    }

    surfaceScalarField::Boundary& phiHB = phiHigh.boundaryFieldRef();
    forAll(phiHB, patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        const labelUList& faceCells = patch.faceCells();
        const scalarField& phiLP = phiLow.boundaryField()[patchi];
        scalarField& phiHP = phiHB[patchi];
        if (phiHP.empty())
        {
            continue;
        }
        scalarField RpN(phiHP.size(), 1);
        scalarField RmN(phiHP.size(), 1);
        if (patch.coupled())
        {
            RpN = Rplus.boundaryField()[patchi].patchNeighbourField();
            RmN = Rminus.boundaryField()[patchi].patchNeighbourField();
        }
        forAll(phiHP, i)
        {
            const scalar A = phiHP[i] - phiLP[i];
            const label P = faceCells[i];
            const scalar theta = A > 0
                ? min(Rm[P], RpN[i])
                : min(Rp[P], RmN[i]);
            if (significant(theta, A, P)) { ++nLimited; }
            phiHP[i] = phiLP[i] + theta*A;
        }
    }

    return nLimited;
}


namespace
{

// theta = min(theta, (limited - low)/(high - low)) face by face
void takeTheta
(
    Foam::surfaceScalarField& theta,
    const Foam::surfaceScalarField& limited,
    const Foam::surfaceScalarField& low,
    const Foam::surfaceScalarField& high
)
{
    using namespace Foam;
    auto update = [](scalar& t, scalar lim, scalar lo, scalar hi)
    {
        const scalar A = hi - lo;
        if (mag(A) > VSMALL)
        {
            t = min(t, max(scalar(0), (lim - lo)/A));
        }
    };
    forAll(theta, facei)
    {
        update(theta[facei], limited[facei], low[facei], high[facei]);
    }
    forAll(theta.boundaryField(), patchi)
    {
        scalarField& tp = theta.boundaryFieldRef()[patchi];
        forAll(tp, facei)
        {
            update
            (
                tp[facei],
                limited.boundaryField()[patchi][facei],
                low.boundaryField()[patchi][facei],
                high.boundaryField()[patchi][facei]
            );
        }
    }
}

} // End anonymous namespace


Foam::label Foam::limitFluxesToBounds
(
    PtrList<surfaceScalarField>& phiHigh,
    const PtrList<surfaceScalarField>& phiLow,
    const UPtrList<volScalarField>& C,
    const volScalarField& Ctotal,
    const scalarField& capacity,
    const scalar dt,
    const scalar lower,
    const scalar upper
)
{
    const fvMesh& mesh = Ctotal.mesh();
    surfaceScalarField theta
    (
        IOobject("theta", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0)
    );
    surfaceScalarField totalHigh(phiHigh[0]);
    surfaceScalarField totalLow(phiLow[0]);
    forAll(phiHigh, i)
    {
        surfaceScalarField limited(phiHigh[i]);
        limitFluxToBounds
        (
            limited, phiLow[i], C[i], capacity, dt, 0, upper
        );
        takeTheta(theta, limited, phiLow[i], phiHigh[i]);
        if (i > 0)
        {
            totalHigh += phiHigh[i];
            totalLow += phiLow[i];
        }
    }
    surfaceScalarField limited(totalHigh);
    limitFluxToBounds
    (
        limited, totalLow, Ctotal, capacity, dt, lower, upper
    );
    takeTheta(theta, limited, totalLow, totalHigh);

    forAll(phiHigh, i)
    {
        phiHigh[i] = phiLow[i] + theta*(phiHigh[i] - phiLow[i]);
    }
    label nLimited = 0;
    forAll(theta, facei)
    {
        if (theta[facei] < 1 - 1e-12)
        {
            ++nLimited;
        }
    }
    return nLimited;
}


// ************************************************************************* //
