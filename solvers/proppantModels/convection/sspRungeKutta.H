/*---------------------------------------------------------------------------*\
    proppant-harness: the explicit time integrators of the concentration
    update, as strong-stability-preserving (SSP) Runge-Kutta tables.
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::sspRungeKutta

Description
    Each scheme is a list of stages in Shu-Osher form,
        C <- a C0 + b (C - c dt R(C)),
    C0 the step's start value and R the residual (net outflow per capacity)
    of the current stage value: every stage is a forward-Euler step of size
    c dt followed by a convex combination. A property the forward-Euler
    step keeps at Courant number Co (the bounded-flux limiter's bounds,
    upwind's monotonicity) the whole step therefore keeps at Courant number
    Co/c_max, i.e. up to the SSP coefficient times Co.
    w is the weight of the stage's residual in the step's net change,
    C(dt) = C0 - dt sum_k w_k R_k, so that the fluxes through the patches
    are summed into the proppant balance exactly as they change C.

    - Euler: one stage; SSP coefficient 1.
    - RK3: Shu & Osher (1988), three stages, third order; SSP coefficient 1.
    - SSPRK43: Kraaijevanger (1991), Spiteri & Ruuth (2002), four stages of
      dt/2, third order; SSP coefficient 2: twice RK3's step for 4/3 of its
      stages, 2/3 of its cost per simulated second at the same stage Courant
      number.

\*---------------------------------------------------------------------------*/

#ifndef sspRungeKutta_H
#define sspRungeKutta_H

#include "scalar.H"
#include "label.H"

namespace Foam
{

struct sspStage
{
    //- Weight of the step's start value
    scalar a;
    //- Weight of the forward-Euler step from the current value
    scalar b;
    //- That step's size, in units of dt
    scalar c;
    //- Weight of this stage's residual in the step's net change
    scalar w;
};

class sspRungeKutta
{
    const sspStage* stages_;
    label size_;

public:

    enum class scheme { EULER, RK3, SSPRK43 };

    explicit sspRungeKutta(const scheme s)
    {
        static const sspStage euler[] = {{0, 1, 1, 1}};
        static const sspStage rk3[] =
        {
            {0, 1, 1, 1.0/6.0},
            {0.75, 0.25, 1, 1.0/6.0},
            {1.0/3.0, 2.0/3.0, 1, 2.0/3.0}
        };
        static const sspStage rk43[] =
        {
            {0, 1, 0.5, 1.0/6.0},
            {0, 1, 0.5, 1.0/6.0},
            {2.0/3.0, 1.0/3.0, 0.5, 1.0/6.0},
            {0, 1, 0.5, 0.5}
        };
        switch (s)
        {
            case scheme::EULER: stages_ = euler; size_ = 1; break;
            case scheme::RK3: stages_ = rk3; size_ = 3; break;
            default: stages_ = rk43; size_ = 4; break;
        }
    }

    label size() const { return size_; }

    const sspStage& operator[](const label k) const { return stages_[k]; }

    //- Whether a stage uses the step's start value (to keep a copy)
    bool needsStartValue() const
    {
        for (label k = 0; k < size_; ++k)
        {
            if (stages_[k].a != 0) { return true; }
        }
        return false;
    }

    //- The Courant number of a whole step whose every forward-Euler stage
    //  is at most Co: Co / max_k c_k
    scalar stepCourant(const scalar Co) const
    {
        scalar cMax = 0;
        for (label k = 0; k < size_; ++k)
        {
            cMax = stages_[k].c > cMax ? stages_[k].c : cMax;
        }
        return Co/cMax;
    }
};

} // End namespace Foam

#endif

// ************************************************************************* //
