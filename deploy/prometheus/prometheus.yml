# Prometheus scraping the multigrasp service (used by docker-compose.yml).
# With MULTIGRASP_API_KEY set and MULTIGRASP_AUTH_METRICS=true (the default), give Prometheus
# the key: uncomment `authorization` and mount the key file.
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
