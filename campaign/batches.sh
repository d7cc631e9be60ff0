#!/bin/bash
# The campaign of VALIDATION.md "Angle of repose (issue 6)" (sustained-motion failure rule,
# rotate-back), in the order it ran.
# BIN = release binary of commit f94b554 up to v2-comp3-cheap, a64d5c8 from v2-comp4-cheap on
# (a64d5c8 only adds the overlap columns; same holds to the last digit), each variant's scene
# then written by sed (campaign/make_scene.sh, since replaced by `surfdem repose --set`, which
# gives the same setups: cli::repose::tests). A rerun today is another realisation (the
# scene builder's beds and dt, spec/repose.md, "Through the scene builder"). One process at a time,
# two threads; results in campaign/out/NAME. Variants with tilt.rotate_back=false only measure the
# critical angle (the tilt-up phase is identical with and without rotate-back).
cd "$(dirname "$0")/.."
BIN=${BIN:-target/release/surfdem}
S=scenes/repose-spheres.toml
C=scenes/repose-composite.toml
CHEAP="material.k1_n_m=1e4 steps_per_collision=15"
G5=1.9634954084936207
r() { campaign/run.sh $BIN "$@"; }
r v2-sph-cheap $S 10 $CHEAP
r v2-comp5-cheap $C 10 tilt.start_deg=20.0 shape.gamma2_rad=[$G5] $CHEAP
r v2-sph-seedmat $S 4 tilt.rotate_back=false
r v2-comp5-seedmat $C 4 tilt.start_deg=20.0 shape.gamma2_rad=[$G5] tilt.rotate_back=false
# gamma2 = k pi/8 as scenes/repose-composite.toml lists them (k = 1..8).
G=(0 0.39269908169872414 0.7853981633974483 1.1780972450961724 1.5707963267948966
   1.9634954084936207 2.356194490192345 2.748893571891069 3.141592653589793)
for k in 1 2 3 4 6 7 8; do
  r v2-comp${k}-cheap $C 5 tilt.start_deg=20.0 shape.gamma2_rad=[${G[$k]}] $CHEAP tilt.rotate_back=false
done
r v2-sph-seedmat-seeds5-10 $S 6 seed=5 tilt.rotate_back=false
r v2-sph-k1e4 $S 4 material.k1_n_m=1e4 tilt.rotate_back=false
r v2-sph-spc15 $S 4 steps_per_collision=15 tilt.rotate_back=false
r v2-sph-cheap-4degps $S 4 tilt.hold_s=0.25 $CHEAP tilt.rotate_back=false
r v2-sph-cheap-1degps $S 4 tilt.step_deg=0.5 $CHEAP tilt.rotate_back=false
r v2-sph-cheap-0.5degps $S 4 tilt.step_deg=0.5 tilt.hold_s=1.0 $CHEAP tilt.rotate_back=false
r v2-sph-cheap-start12 $S 4 tilt.start_deg=12.0 $CHEAP tilt.rotate_back=false
r v2-sph-seedmat-1degps $S 2 tilt.step_deg=0.5 tilt.rotate_back=false
r v2-sph-cheap-0.1degps $S 2 tilt.step_deg=0.1 tilt.hold_s=1.0 $CHEAP tilt.rotate_back=false
r v2-sph-cheap-box4x6 $S 10 box_d=[4.0,6.0] $CHEAP tilt.rotate_back=false
r v2-sph-cheap-box8x8 $S 10 box_d=[8.0,8.0] $CHEAP tilt.rotate_back=false
r v2-comp5-seedmat-seeds5-10 $C 6 seed=5 tilt.start_deg=20.0 shape.gamma2_rad=[$G5] tilt.rotate_back=false
r v2-comp5-k1e4 $C 4 tilt.start_deg=20.0 shape.gamma2_rad=[$G5] material.k1_n_m=1e4 tilt.rotate_back=false
r v2-comp5-spc15 $C 4 tilt.start_deg=20.0 shape.gamma2_rad=[$G5] steps_per_collision=15 tilt.rotate_back=false
r v2-sph-seedmat-0.1degps $S 2 tilt.step_deg=0.1 tilt.hold_s=1.0 tilt.rotate_back=false
# Fig. 5.4 from the cheap runs.
$BIN plot campaign/out/fig-5.4 --pool campaign/out/v2-sph-cheap campaign/out/v2-comp{1,2,3,4,5,6,7,8}-cheap
