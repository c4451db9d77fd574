# A faster 7-phase kick (issue 12): 1.58 s precise, 1.60 s strong, instead of 2.20 / 2.22 s.
#   kick_sim --config config/fast_kick.yaml ...
# Post-kick heel-toe rocking (post_kick_edge_ticks) stays at 0 of ~213 ticks (default and strong
# kick; also with kp x0.9/x1.1, masses +-2 %, 2 ticks delay, FSR noise), where the earlier fast
# split (return and put-down 0.2 s) had 14-16 (4-23 under the same perturbations).
#
# Why the robot rocks: at the end of the kick curve the servos, which lag the command, have the
# kicking foot moving at 1.1-1.5 m/s (the command only 0.6 m/s); the return stops it within ~40 ms.
# The multi-body ZMP moves by about 0.25 m_leg * a_foot / (M g), more than the 8 cm from sole
# centre to heel, so the support sole tips onto its heel (the true ZMP sits on the heel edge for
# ~0.15 s in every kick, also the 2.2 s one) and the body rings at ~2.2 Hz on its compliant
# ankle. Nothing in the plan damps it (the cart-table ZMP reference stays at the sole centre; the
# CoM stabiliser gain is 0) except the arms' reaction:
# - The reaction's ZMP shift is the ZMP error high-passed by the arms' return spring,
#   s^2/(s^2 + 2 zeta w s + w^2). At 2.2 Hz a 1 Hz return leads the error by ~48 deg, so the arms
#   act mostly as a spring: they store up to 0.5 rad during the return and put-down and unwind
#   it (about 20 rad/s^2, ~3 cm of ZMP) after the put-down, into the centre phase (0.21 rad left
#   at its start): the rocking grew there. A 1.5 Hz ShoulderPitch return leads by ~68 deg (mostly
#   a damper; the offset peaks at 0.32 rad and is back by the centre phase). The roll axis keeps
#   1 Hz: after a side-back kick it
#   carries a long outward push (with 1.5 Hz on roll the 150 deg kick falls; with 2 Hz on pitch
#   the +-150 deg kicks fall).
# - Return and put-down keep their 0.25 s: at 0.2 s the put-down ends, and the post-kick window
#   starts, in the ringing, and the +-150 deg side-back kicks fall outwards over the support sole
#   after the faster return.
# The time comes from the lean (0.5 -> 0.3 s; preview control keeps the capture point in the
# support sole; with 0.25 s more of the CoM shift is left for the lift), the lift (0.25 -> 0.2 s),
# and the centre phase (0.5 -> 0.13 s: both feet are down, the CoM finishes its way to the middle
# in the stand phase; motion_stable 0.72 s after the end, 0.65 s for the 2.2 s kick). Swing back
# and kick keep 0.25 / 0.2 s (see the foot-lag notes of the earlier split: a shorter swing back
# overshoots, a shorter lift strikes high).
# Costs (kick_sim): the CoM's lateral swing to the middle is faster, the true ZMP touches an outer
# side edge of a sole for 13 (precise) / 21 (strong) post-kick ticks (2.2 s kick: 9 / 0), and the
# capture point leaves the two-foot polygon by up to 3.8 cm in the stand phase (2.2 s: stays
# inside). The kick phase lasts distance.foot_lag_s (4 ticks) past the curve's end, so that the
# lagging foot has passed its strike before the return reverses it (KickPhaseTicks in
# kick_engine.cc); the centre phase gives those 0.04 s back (0.13 -> 0.09 s, 1.58 s in all).
# Before that the +-150 deg heel kicks erred ~40 deg: the heel rode onto the ball after the strike
# and drags it; the 2.2 s kick does the same with every link mass +2 % (37 / 40 deg), so that
# is a knife edge of the heel kick, not of these durations.
phases:
  durations: {lean_s: 0.3, lift_s: 0.2, swing_back_s: 0.25, kick_precise_s: 0.2, kick_strong_s: 0.14,
              return_s: 0.25, put_down_s: 0.25, center_s: 0.09}
arms:
  reaction: {pitch_return_hz: 1.5}
