/*---------------------------------------------------------------------------*\
    proppant-harness: injection model portInjection.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::PortInjection

Description
    Parcels through an inlet port, their number following the port's proppant
    flow exactly: by time t the port has received N(t) parcels, rounded to the
    nearest whole parcel,

        N(t) = int_0^t Q(t') C(t') dt' / (nParticle pi/6 d^3),

    with Q the slurry flow [m^3/s] and C the proppant volume fraction, both
    Function1s of time (a constant, or a table for an injection schedule).
    The remainder carries over from step to step, so the injected proppant
    is within half a parcel of the schedule's at every time. (OpenFOAM's
    patchInjection rounds parcelsPerSecond to a whole number, draws the
    remainder at random, and injects nothing while a step's share is below
    one parcel.) A parcel enters at the port's mean slurry speed Q/A along
    the inward normal, A the patch's real area, so the parcels follow the
    fluid's flowRateInletVelocity condition.

    Everything else (positions spread over the patch by face area, the
    fixed parcel basis) is patchInjection's: this class inherits it.

Usage (kinematicCloudProperties, injectionModels)
    inlet1
    {
        type            portInjection;
        patch           inlet1;
        parcelBasisType fixed;
        nParticle       12.5;
        flowRate        1.26e-4;        // Function1 [m^3/s]
        concentration   0.07;           // Function1 [-]
        rhoParticle     2650;           // optional: a proppant class's
        sizeDistribution { type fixedValue; fixedValueDistribution { value 4.5e-4; } }
        massTotal       0;
        SOI             0;
        duration        60;
        // patchInjection's own entries, unused here:
        parcelsPerSecond 0;
        U0              (0 0 0);
        flowRateProfile constant 1;
    }

SourceFiles
    PortInjection.C

\*---------------------------------------------------------------------------*/

#ifndef PortInjection_H
#define PortInjection_H

#include "PatchInjection.H"
#include "TimeFunction1.H"
#include "parcelDensity.H"

namespace Foam
{

template<class CloudType>
class PortInjection
:
    public PatchInjection<CloudType>
{
    //- Slurry flow through the port [m^3/s]
    TimeFunction1<scalar> flowRate_;

    //- Proppant volume fraction of the slurry [-]
    TimeFunction1<scalar> concentration_;

    //- Proppant volume of one parcel [m^3]
    scalar parcelVolume_;

    //- The parcels' density (optional rhoParticle: a proppant class's)
    parcelDensity density_;

    //- Inward unit normal over the patch's real area [1/m^2]
    vector inwardPerArea_;

    //- Proppant volume due from the start of injection to integratedTo_
    scalar volumeDue_;

    //- Time (relative to SOI) up to which volumeDue_ is integrated
    scalar integratedTo_;

    //- Parcels handed out so far (-1: not started)
    label parcelsGiven_;

    //- Proppant volume flow Q C at a time relative to SOI [m^3/s]
    scalar proppantFlow(const scalar t) const;

    //- Proppant volume of the schedule over [t0, t1] (relative to SOI)
    scalar proppantVolume(const scalar t0, const scalar t1, const label n) const;

    void setGeometry();

public:

    TypeName("portInjection");

    PortInjection
    (
        const dictionary& dict,
        CloudType& owner,
        const word& modelName
    );

    PortInjection(const PortInjection<CloudType>& im);

    virtual autoPtr<InjectionModel<CloudType>> clone() const
    {
        return autoPtr<InjectionModel<CloudType>>
        (
            new PortInjection<CloudType>(*this)
        );
    }

    virtual ~PortInjection() = default;

    virtual void updateMesh();

    //- The port's slurry flow [m^3/s] and proppant fraction at a time
    scalar flowRate(const scalar time) const
    {
        return flowRate_.value(time);
    }
    scalar concentration(const scalar time) const
    {
        return concentration_.value(time);
    }

    //- Whole parcels due by time1 and not yet given
    virtual label parcelsToInject(const scalar time0, const scalar time1);

    //- Proppant volume of the schedule over [time0, time1] [m^3]
    virtual scalar volumeToInject(const scalar time0, const scalar time1);

    //- patchInjection's properties, then the velocity of the current flow
    virtual void setProperties
    (
        const label parcelI,
        const label nParcels,
        const scalar time,
        typename CloudType::parcelType& parcel
    );
};

} // End namespace Foam

#ifdef NoRepository
    #include "PortInjection.C"
#endif

#endif
