# brazilian-disc: the Brazilian (splitting) test of a disc between two rigid platens, rate-free.
#
# A disc of radius R = 25 mm (D = 50 mm, t = 1 m, plane strain, rock-38 with sigma_t = 3 MPa and
# c = 10 MPa, so that tension governs) pressed between two flat rigid platens that touch it on
# arcs of half-angle alpha = 5 deg at the top and the bottom. The platens are frictionless:
# the top arc's particles move down together (vy), the bottom arc's are held vertically (uy = 0),
# and both are free along the platen, so that the two halves of a split disc can move apart;
# the bottom point is held horizontally (the rigid translation). The curve is the top arc's
# (its reaction against its displacement, y: the one component its condition prescribes).
#
# assumed: the size, the contact arcs and the material are ours (the paper has no Brazilian test).
# assumed: the loading arcs are fixed (no contact growth): at the peak the platen has moved
#   ~20 um, while the contact half-width would grow to ~1 mm in a Hertz estimate, smaller than
#   the 2.2 mm of the arc.
#
# Expected answer (Hondros 1959, a uniform radial pressure p on the two arcs, the load
# P = 2 alpha R t p): at the centre sigma_xx = (2 P / (pi D t)) (sin 2 alpha - alpha) / alpha,
# the largest tension in the disc. The disc splits when it reaches sigma_t:
#   P = sigma_t pi D t alpha / (2 (sin 2 alpha - alpha))
#     = 3e6 x pi x 0.05 x 1 / 2 / 0.98986 = 235 619 N / 0.98986 = 238.03 kN
# (the line-load formula sigma_t = 2 P / (pi D t) gives 235.6 kN). The first spring breaks at the
# centre and the split runs along the loaded diameter. The rigid platen does not press with a
# uniform pressure (a flat punch loads the arc's ends more), and the particle-spring criterion
# reads a particle stress averaged over a patch of triangles: measured with the event-driven
# driver at h = 2 and 1.5 mm, 241.8 to 247.9 kN on the five distributions (+1.6 % to +4.2 %),
# declared within 5 %.
case: brazilian-disc
description: >-
  Brazilian splitting test of a 50 mm disc (sigma_t = 3 MPa) between frictionless rigid platens
  on arcs of +-5 deg, event-driven (rate-free): the splitting load against Hondros.
expected: >-
  P = sigma_t pi D t alpha / (2 (sin 2 alpha - alpha)) = 238.03 kN (Hondros, alpha = 5 deg),
  the first break at the centre, the split along the loaded diameter.
geometry:
  type: domain
  outer:
    - {type: arc, center: [0, 0], radius: 0.025, angles: [85, 95], name: top-platen}
    - {type: arc, center: [0, 0], radius: 0.025, angles: [95, 265], name: left-arc}
    - {type: arc, center: [0, 0], radius: 0.025, angles: [265, 275], name: bottom-platen}
    - {type: arc, center: [0, 0], radius: 0.025, angles: [275, 445], name: right-arc}
particles:
  distribution: mesh
  spacing: 0.002
material:
  tensile_strength: 3.0e6
  cohesion: 10.0e6
model:
  features: failure
solver:
  method: event-driven
boundary_conditions:
  - {on: top-platen, vy: -0.02}
  - {on: bottom-platen, uy: 0}
  - {on: point, point: [0, -0.025], ux: 0}
loading:
  duration: 0.004
outputs:
  curve: top-platen
