# Snakemake 7 profile for a Slurm cluster: snakemake --profile workflow/profiles/slurm ...
# Set your account and partition; each lubdyn run is one single-core job.
slurm: true
jobs: 100
keep-going: true
rerun-incomplete: true
default-resources:
  - slurm_account=YOUR_ACCOUNT
  - slurm_partition=YOUR_PARTITION
  - runtime=1440
  - mem_mb=500
