# A small block for the shard tests: 3 rows of 3 trees, the vehicle down all 4 alleys, LADAR and
# GPS only, the volumetry on; cut into shards by tests/slurm/slurm_shard_test.sh.
name: shard_block
seed: 5
grove:
  rows: 3
  trees_per_row: 3
  tree_spacing_m: 4.0
  row_spacing_m: 6.0
  canopy: {radius_m: [1.0, 1.5]}
  leaves: {area_density_m2_per_m3: 1.0}
platform:
  type: vehicle
  vehicle: {path: serpentine, alleys: 4, alley_step: 1, speed_mps: 1.0, camera: false}
sensors:
  ladar: {beams: 181}
pipeline:
  volumetry: {enabled: true}
