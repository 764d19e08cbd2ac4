# A factory feeds coarse wheat plants (3 657 spheres each) into a box region while the run
# goes on: 4 plants between 0 and 4 ms, lying along x, each turned at random about its axis,
# thrown at 2 m/s down onto a steel plate. docs/factory.md lists every key.
name: plants-from-factory
seed: 7
time: {duration_s: 0.01}
walls:
  - {name: plate, type: plane, material: steel, point_m: [0, 0, -0.03], normal: [0, 0, 1]}
factories:
  - name: feeder
    plant: {fidelity: coarse}
    count: 4
    start_s: 0.0
    end_s: 0.004
    region: {min_m: [-0.02, -0.05, 0.0], max_m: [0.02, 0.05, 0.01]}
    velocity_m_s: [0, 0, -2.0]
    orientation: aligned
    direction: [1, 0, 0]
output: {interval_s: 0.002}
