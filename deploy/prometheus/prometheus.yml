# Prometheus scraping the multigrasp service (used by docker-compose.yml).
# With MULTIGRASP_API_KEY set and MULTIGRASP_AUTH_METRICS=true (the default), give Prometheus
# the key: uncomment `authorization` and mount the key file (in every multigrasp job).
global:
  scrape_interval: 5s
  evaluation_interval: 15s

scrape_configs:
  - job_name: multigrasp
    metrics_path: /metrics
    static_configs:
      - targets: ["multigrasp:8000"]
        labels:
          service: multigrasp
    # authorization:
    #   type: Bearer
    #   credentials_file: /etc/prometheus/multigrasp-api-key

  # The fleet (`docker compose --profile fleet up`): every replica of `multigrasp-replica`,
  # found through Docker's DNS (one A record per replica), scraped directly rather than
  # through the balancer, so each replica is its own `instance` and sums stay exact. Without
  # the profile the name does not resolve and the job has no targets.
  - job_name: multigrasp-fleet
    metrics_path: /metrics
    dns_sd_configs:
      - names: ["multigrasp-replica"]
        type: A
        port: 8000
        refresh_interval: 10s
    relabel_configs:
      - target_label: service
        replacement: multigrasp
    # authorization:
    #   type: Bearer
    #   credentials_file: /etc/prometheus/multigrasp-api-key

  # the fleet's balancer (HAProxy's exporter: per replica up/down, sessions, retries)
  - job_name: balancer
    metrics_path: /metrics
    static_configs:
      - targets: ["balancer:8404"]
