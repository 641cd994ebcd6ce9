/*---------------------------------------------------------------------------*\
    proppant-harness: the packing ramp, shared by both methods.
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The smooth step with which both methods reach close packing Ccp over the
    band [Ccp - width, Ccp] (width = caseParameters packingCutoffWidth):

        ramp(C) = 0 below Ccp - width, 3 xi^2 - 2 xi^3 inside (xi = (C - Ccp +
        width)/width), 1 from Ccp on.

    The concentration method's settling cut-off is 1 - ramp
    (proppantClosures::packingCutoff); MP-PIC's particle stress switches on
    with it (ParticleStressForce) and its packing barrier closes with it
    (PackingBarrierForce). The same band in both: the bank is packed where
    the concentration method stops settling and where MP-PIC's parcels start
    to bear each other's weight.

    Python mirror: harness/closures.py packing_ramp.

\*---------------------------------------------------------------------------*/

#ifndef packingRamp_H
#define packingRamp_H

#include "scalar.H"

namespace Foam
{

inline scalar packingRamp
(
    const scalar C,
    const scalar closePacking,
    const scalar width
)
{
    const scalar xi = (C - (closePacking - width))/width;
    if (xi <= 0) { return 0; }
    if (xi >= 1) { return 1; }
    return xi*xi*(3 - 2*xi);
}

} // End namespace Foam

#endif
