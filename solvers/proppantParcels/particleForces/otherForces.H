/*---------------------------------------------------------------------------*\
    proppant-harness: what the other forces of a parcel do over a sub-step.
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    packingBarrier and wallDamping choose their force from the velocity the
    sub-step ends with, u_new = (u + dt a)/(1 + dt b) in OpenFOAM's Euler
    integration, so they need a and b without themselves: the coupled forces'
    acceleration (Sp Uc + Su)/m with their implicit rate b = Sp/m, plus the
    non-coupled forces' Su/m, each force `skip` names left out.

\*---------------------------------------------------------------------------*/

#ifndef otherForces_H
#define otherForces_H

#include "forceSuSp.H"

namespace Foam
{

//- The acceleration a of the cloud's forces but those skip(force) names, and
//  (into b) the coupled forces' implicit rate
template<class CloudType, class Skip>
vector otherForcesAcceleration
(
    const CloudType& cloud,
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc,
    const Skip& skip,
    scalar& b
)
{
    const typename CloudType::forceType& forces = cloud.forces();
    const forceSuSp Fcp(forces.calcCoupled(p, td, dt, mass, Re, muc));
    b = Fcp.Sp()/mass;
    vector a((Fcp.Sp()*td.Uc() + Fcp.Su())/mass);
    forAll(forces, i)
    {
        if (!skip(forces[i]))
        {
            a += forces[i].calcNonCoupled(p, td, dt, mass, Re, muc).Su()/mass;
        }
    }
    return a;
}

} // End namespace Foam

#endif
