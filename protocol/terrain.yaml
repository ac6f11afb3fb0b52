# Terrain profiles (paper Sec. IV, Fig. 2b; docs/platform.md, terrain). The pipeline
# resolves a study's profile name to one of the fully resolved mappings under `profiles:`
# and passes it as a run spec's `terrain:` (docs/interfaces.md, run spec). Degrees at this
# boundary, metres otherwise. x = 0 is the fillet start; a run starts approach.settle_s
# (vehicle.yaml) at its target speed before its latch point (sim.spec.start_x).
# The ground, gap floor and landing are the plane z = 0 (theta_surf = 0); gap_m places the
# landing zone after the back face. Rejected by sim: R_f (1 - cos a) (+ the kicker lip rise)
# >= rise_m.

mesh:
  facet_deg: 0.25                     # fillet and lip facets (0.25-0.5 deg; sim.spec refuses more than 0.5)
  width_m: 10.0                       # extrusion width across y
  washboard_points_per_wavelength: 16

profiles:
  flat: {profile: flat, angle_deg: null, rise_m: null, fillet_radius_m: null,
         lip_radius_m: null, lip_arc_m: null, gap_m: null, washboard: null}
  # tabletop-fillet ramps, 3 m rise, 10 m fillet: calibration / boundary / speed ladders
  tabletop_20: {profile: tabletop, angle_deg: 20.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_25: {profile: tabletop, angle_deg: 25.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_30: {profile: tabletop, angle_deg: 30.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_35: {profile: tabletop, angle_deg: 35.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_40: {profile: tabletop, angle_deg: 40.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_45: {profile: tabletop, angle_deg: 45.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  # screening at 35 deg: ramp rise 5 / 7 m
  tabletop_35_rise5: {profile: tabletop, angle_deg: 35.0, rise_m: 5.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_35_rise7: {profile: tabletop, angle_deg: 35.0, rise_m: 7.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  # entry-fillet sensitivity (3 / 5 / 10 m: on a prototype R_f moved landing pitch strongly)
  tabletop_35_fillet3: {profile: tabletop, angle_deg: 35.0, rise_m: 3.0, fillet_radius_m: 3.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_35_fillet5: {profile: tabletop, angle_deg: 35.0, rise_m: 3.0, fillet_radius_m: 5.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_40_fillet3: {profile: tabletop, angle_deg: 40.0, rise_m: 3.0, fillet_radius_m: 3.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  tabletop_40_fillet5: {profile: tabletop, angle_deg: 40.0, rise_m: 3.0, fillet_radius_m: 5.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: null}
  # convex-lip kickers: mechanism R = 35 m, held-out R = 22 m, arc 3.05 / 4.89 m
  kicker_20_r35_arc305: {profile: kicker, angle_deg: 20.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: 35.0, lip_arc_m: 3.05, gap_m: 15.0, washboard: null}
  kicker_20_r35_arc489: {profile: kicker, angle_deg: 20.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: 35.0, lip_arc_m: 4.89, gap_m: 15.0, washboard: null}
  kicker_20_r22_arc305: {profile: kicker, angle_deg: 20.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: 22.0, lip_arc_m: 3.05, gap_m: 15.0, washboard: null}
  kicker_20_r22_arc489: {profile: kicker, angle_deg: 20.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: 22.0, lip_arc_m: 4.89, gap_m: 15.0, washboard: null}
  # washboard run-up before the 35 deg tabletop (roughness flag true)
  washboard_35: {profile: tabletop, angle_deg: 35.0, rise_m: 3.0, fillet_radius_m: 10.0,
    lip_radius_m: null, lip_arc_m: null, gap_m: 15.0, washboard: {amplitude_m: 0.04, wavelength_m: 2.0, count: 8}}
