# Issue 12: the M113's left track assembly (configs/vehicles/m113) on the
# track test rig (`motive track-rig`, docs/cli.md): the chassis fixed, a
# post under each of the five road wheels, the sprocket held by the brake.
# The track settles on the posts (2 s), then posts 0 and 2 in turn and then
# all five move through +-5 cm in five held points.  A step of 1 ms (the
# M113 scenarios take 0.5 ms) halves the cost; the rig's test runs at it.
Name: M113 left track on the track rig
Type: TrackTestRig
Track Assembly Input File: vehicles/m113/M113_TrackAssemblySinglePin_Left.yaml
Post Travel [m]: 0.05
Posts: [0, 2]
Step [s]: 1.0e-3
Sweeps:
  Points: 5
Output:
  File: m113_track_rig.csv
  Report: m113_track_rig.html
