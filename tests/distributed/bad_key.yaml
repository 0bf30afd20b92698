# An input error under mpirun (mpi_test.py bad-input): the typo on line 12 must end the job with exit
# code 1 and rank 0's one message naming the file, line and key.
bands:
  - {name: red, nm: 671}
materials:
  leaf: {reflectance: [0.07], transmittance: [0.03]}
  soil: {reflectance: [0.19]}
scene:
  tile: [1, 1]
  random_leaves: {count: 10, size: 0.05, layer: [0.3, 1.0]}
  ground: {facet: 0.5}
sun: {zenit: 30, azimuth: 180}
