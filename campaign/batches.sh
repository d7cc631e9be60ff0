#!/bin/bash
# The campaign of VALIDATION.md "Angle of repose (issue 6)", in the order it ran (one process at
# a time, two threads). B1 = release binary of commit 62ce6e3 (θ0 hold also tested), B2 = of
# commit 704a4b8 or later (final rule); table.py applies the final rule to both.
cd "$(dirname "$0")/.."
B1=${B1:-target/release/surfdem}; B2=${B2:-target/release/surfdem}
S=scenes/repose-spheres.toml
C=scenes/repose-composite.toml
CHEAP="k1_n_m=1e4 steps_per_collision=15"
# sphere cost table (B1)
campaign/run.sh $B1 sph-B-2degps-k1e5-spc30 $S 4 hold_s=0.5
campaign/run.sh $B1 sph-k1e4 $S 4 hold_s=0.5 k1_n_m=1e4
campaign/run.sh $B1 sph-spc15 $S 4 hold_s=0.5 steps_per_collision=15
campaign/run.sh $B1 sph-cheap-k1e4-spc15 $S 4 hold_s=0.5 $CHEAP
campaign/run.sh $B1 comp-cheap-seeds1-2 $C 2 hold_s=0.5 start_deg=20.0 $CHEAP
# (B2 from here)
campaign/run.sh $B2 sph-cheap-4degps $S 4 hold_s=0.25 $CHEAP
campaign/run.sh $B2 sph-cheap-1degps $S 4 hold_s=0.5 step_deg=0.5 $CHEAP
campaign/run.sh $B2 sph-cheap-0.5degps $S 4 hold_s=1.0 step_deg=0.5 $CHEAP
campaign/run.sh $B2 sph-cheap-seeds5-10 $S 6 hold_s=0.5 seed=5 $CHEAP
campaign/run.sh $B2 comp-cheap-seeds3-4 $C 2 hold_s=0.5 start_deg=20.0 seed=3 $CHEAP
campaign/run.sh $B2 comp-5pi8-k1e5-spc30 $C 2 hold_s=0.5 start_deg=20.0 gamma2_rad=[1.9634954084936207]
campaign/run.sh $B2 sph-cheap-0.1degps-seedrate $S 2 hold_s=1.0 step_deg=0.1 $CHEAP
campaign/run.sh $B2 sph-cheap-start12 $S 4 hold_s=0.5 start_deg=12.0 $CHEAP
campaign/run.sh $B2 sph-1degps-k1e5-spc30 $S 2 hold_s=0.5 step_deg=0.5
campaign/run.sh $B2 comp-5pi8-k1e5-spc30-seeds3-4 $C 2 hold_s=0.5 start_deg=20.0 seed=3 gamma2_rad=[1.9634954084936207]
