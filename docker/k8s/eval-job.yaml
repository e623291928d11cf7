# Sharded evaluation on Kubernetes: an Indexed Job whose pods each run one shard of a
# route file (`--shard $JOB_COMPLETION_INDEX/N`) into a shared volume, then a Job that
# merges the shards into one results.json (the same as one unsharded run with the same
# seed). Build and push the image first (docker/Dockerfile), set N in both places
# (completions and SHARDS), and provide a ReadWriteMany volume claim "tat-sumo-results".
# The agent and its model are the env AGENT and MODEL (MODEL empty: the agent's shipped
# model, models/<agent>); EVAL_ARGS holds any other `tat-sumo eval` flags, split on spaces
# (e.g. "--no-traffic --route 0 --route 1"). `kubectl set env` changes them without editing:
#   kubectl set env --local -f docker/k8s/eval-job.yaml AGENT=tat-ct MODEL=/results/model -o yaml | kubectl apply -f -
#   kubectl apply -f docker/k8s/eval-job.yaml
#   kubectl wait --for=condition=complete job/tat-sumo-eval --timeout=24h
#   kubectl apply -f docker/k8s/merge-job.yaml
apiVersion: batch/v1
kind: Job
metadata:
  name: tat-sumo-eval
spec:
  completionMode: Indexed
  completions: 8          # = SHARDS
  parallelism: 8
  backoffLimit: 16        # a pod that dies is restarted; --resume keeps what it wrote
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: eval
          image: tat-sumo:latest
          env:
            - name: SHARDS
              value: "8"
            - name: ROUTES
              value: routes/town05_short.xml
            - name: AGENT      # as `tat-sumo eval --agent`: tat (the shipped TAT-CT), expert, ...
              value: tat
            - name: MODEL      # a model directory in the image or on a volume; "" = models/<agent>
              value: ""
            - name: SEED
              value: "0"
            - name: EVAL_ARGS
              value: ""
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec tat-sumo eval --routes "$ROUTES" --agent "$AGENT" ${MODEL:+--model "$MODEL"}
              --jobs 1 --seed "$SEED" --shard "$JOB_COMPLETION_INDEX/$SHARDS" --resume
              --out "/results/shard-$JOB_COMPLETION_INDEX" $EVAL_ARGS
          resources:
            requests: { cpu: "2", memory: "2Gi" }
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: tat-sumo-results }
