# Snakemake 7 profile for a Slurm cluster: every step is one sbatch job with the step's threads
# as CPUs. Adjust partition/account below for your site, then run from the repository root:
#   snakemake -s pipelines/Snakefile --configfile pipelines/campaigns/paper.yaml --profile pipelines/profiles/slurm
# Check the graph without submitting anything: add -n (CI does this; no cluster is needed).
# A step that fails is retried once from its start (Snakemake clears a step's outputs, so an
# interrupted indent does not resume from its checkpoint here; run it by hand with --restart).
cluster: >-
  mkdir -p results/slurm-logs &&
  sbatch --parsable --job-name=madem-{rule} --cpus-per-task={threads}
  --mem={resources.mem_mb} --time={resources.runtime}
  --output=results/slurm-logs/{rule}-%j.out
# site options (partition, account) go at the end of `cluster`, e.g. --partition=compute

jobs: 64                      # steps in the queue at once
default-resources:
  - mem_mb=4000               # 4000 particles need < 1 GB; FE tables < 2 GB per rank
  - runtime=600               # minutes: an 800 nN indent at 0.1 m/s takes about 40 min on 2 cores
latency-wait: 120             # shared file systems
restart-times: 1
rerun-incomplete: true
printshellcmds: true
keep-going: true
