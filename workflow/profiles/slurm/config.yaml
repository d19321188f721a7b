# A Snakemake 7 profile that submits each part as a Slurm job: `snakemake --profile workflow/profiles/slurm
# --configfile my_parts.yaml`. Any scheduler with a submit command works the same way: change `cluster`.
cluster: "sbatch --job-name=hexdom-{wildcards.part} --cpus-per-task={threads} --mem={resources.mem_mb}M --output=logs/%x-%j.log"
jobs: 100                 # parts queued at once
latency-wait: 60          # seconds to wait for a shared file system to show a job's outputs
restart-times: 0          # a part that fails is reported, not retried
keep-going: true          # the other parts go on
printshellcmds: true
