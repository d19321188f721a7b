# The parts to mesh and how; every key but `parts` has a default. Paths are relative to where snakemake runs.
hexdom: hexdom                # the hexdom binary
output_dir: meshes            # a mesh, a report per part, and summary.{csv,md,json}
format: vtu                   # vtu | msh | inp
options: ["--size", "5%"]     # hexdom mesh options for every part
part_options: {}              # per part (by file name without extension): more options, e.g. {lever: ["--size", "3%"]}
threads_per_part: 2
mem_mb_per_part: 4000         # what the scheduler reserves for a part without --size; else hexdom's estimate
parts:
  - data/paper/cube_h0.1.stl
  - data/real/anchor.off
  - data/real/hinge.stl
