# Issue 9 point 5: the benchmark with each "skip what a scene doesn't need" switched off in
# turn, against the case default (both skips on): contact among every fracturable tet instead
# of the tets with a free face (fdem.contact.candidates), and a jointed surround (every tet
# outside the fracturable zone discrete, its joints unbreakable) instead of a continuum one
# (fdem.mesh.surround). fdem_wall_s / fdem_steps is the cost; the crater columns the change.
sweep:
  name: sidobre-benchmark-skips
  base: .
  parameters:
    - key: fdem.contact.candidates
      values: [free_faces, all, free_faces]
      linked:
        - key: fdem.mesh.surround
          values: [continuum, continuum, jointed]
  metrics: [max_depth_m, width_m, removed_volume_m3, removed_fragments, broken_joints, end_time_s, fdem_wall_s, fdem_steps]
