# Joins the shards written by eval-job.yaml into /results/merged/results.json.
apiVersion: batch/v1
kind: Job
metadata:
  name: tat-sumo-merge
spec:
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: merge
          image: tat-sumo:latest
          command: ["/bin/sh", "-c"]
          args: ["tat-sumo merge /results/shard-* --out /results/merged"]
          volumeMounts:
            - { name: results, mountPath: /results }
      volumes:
        - name: results
          persistentVolumeClaim: { claimName: tat-sumo-results }
