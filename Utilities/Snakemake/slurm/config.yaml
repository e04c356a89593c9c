# Snakemake 7.21 profile for SLURM (its native executor): every case is an sbatch job
# asking for the threads, mem_mb and runtime (minutes) of the case's estimate.
#   snakemake -s Utilities/Snakemake/Snakefile --profile Utilities/Snakemake/slurm \
#       --config input=... output=... options="--phases 3"
# Set the partition (and account, where the cluster wants one) for your site.
slurm: true
jobs: 100
latency-wait: 60
rerun-incomplete: true
default-resources:
  - slurm_partition=debug
  - mem_mb=2000
  - runtime=60
