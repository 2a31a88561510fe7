# The service, Prometheus scraping it, and Grafana with the multigrasp dashboard provisioned.
#   docker compose up --build
#   service: http://127.0.0.1:8000/docs   Prometheus: http://127.0.0.1:9090   Grafana: http://127.0.0.1:3000
services:
  multigrasp:
    build: .
    image: multigrasp:0.1.0
    ports:
      - "127.0.0.1:8000:8000"
    environment:
      MULTIGRASP_WORKERS: "2"
      MULTIGRASP_LOG_JSON: "true"
    restart: unless-stopped

  prometheus:
    image: prom/prometheus:v2.53.0
    command:
      - --config.file=/etc/prometheus/prometheus.yml
      - --storage.tsdb.retention.time=15d
    volumes:
      - ./deploy/prometheus/prometheus.yml:/etc/prometheus/prometheus.yml:ro
    ports:
      - "127.0.0.1:9090:9090"
    depends_on:
      - multigrasp
    restart: unless-stopped

  grafana:
    image: grafana/grafana:11.1.0
    environment:
      GF_AUTH_ANONYMOUS_ENABLED: "true"
      GF_AUTH_ANONYMOUS_ORG_ROLE: Viewer
      GF_DASHBOARDS_DEFAULT_HOME_DASHBOARD_PATH: /var/lib/grafana/dashboards/multigrasp.json
    volumes:
      - ./deploy/grafana/provisioning:/etc/grafana/provisioning:ro
      - ./deploy/grafana/dashboards:/var/lib/grafana/dashboards:ro
    ports:
      - "127.0.0.1:3000:3000"
    depends_on:
      - prometheus
    restart: unless-stopped
