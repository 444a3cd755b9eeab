# Snakemake 7 profile for a Slurm cluster: every step is one sbatch job with the step's threads
# as CPUs. Adjust partition/account below for your site, then run from the repository root:
#   snakemake -s pipelines/Snakefile --configfile pipelines/campaigns/paper.yaml --profile pipelines/profiles/slurm
# Check the graph without submitting anything: add -n (CI does this; no cluster is needed).
# A step that fails is retried once; an interrupted indent or prepare resumes from its checkpoint
# (the rule's output is a marker, so Snakemake never clears the run folder).
cluster: >-
  mkdir -p results/slurm-logs &&
  sbatch --parsable --job-name=madem-{rule} --cpus-per-task={threads}
  --mem={resources.mem_mb} --time={resources.runtime}
  --output=results/slurm-logs/{rule}-%j.out
# site options (partition, account) go at the end of `cluster`, e.g. --partition=compute
cluster-status: status.py     # (beside this file) a job Slurm ends — time limit, OOM, scancel — is seen as failed
cluster-cancel: scancel       # Ctrl-C cancels the submitted jobs

jobs: 64                      # steps in the queue at once
default-resources:
  - mem_mb=4000               # 4000 particles need < 1 GB; FE tables < 2 GB per rank
  - runtime=600               # minutes: an 800 nN indent at 0.1 m/s takes about 40 min on 2 cores
set-resources:                # per rule (minutes, MB)
  - figure:runtime=30
  - report:runtime=30
  - validate_table:runtime=30
  - fe_table:mem_mb=8000
latency-wait: 120             # shared file systems
restart-times: 1
rerun-incomplete: true
printshellcmds: true
keep-going: true
