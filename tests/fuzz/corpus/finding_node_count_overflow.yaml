tank: {length: 1e12, depth: 1}
time: {dt: 0.1, end: 1}
wavemaker: {type: none}
bodies:
  - {name: b, shape: circle, radius: 0.2, position: [5, 0], mass: 1, inertia: 1}
