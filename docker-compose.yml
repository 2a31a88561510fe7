# The service, Prometheus scraping it, and Grafana with the multigrasp dashboard provisioned.
#   docker compose up --build
#   service: http://127.0.0.1:8000/docs   Prometheus: http://127.0.0.1:9090   Grafana: http://127.0.0.1:3000
#
# A fleet (profile `fleet`): MULTIGRASP_REPLICAS replicas (default 3, at most 8: the balancer's
# slots) sharing one PostgreSQL outcome store, behind HAProxy; Prometheus scrapes every replica.
#   MULTIGRASP_PG_PASSWORD=... docker compose --profile fleet up --build
#   fleet: http://127.0.0.1:8080/docs   balancer metrics: http://127.0.0.1:8404/metrics
# (service README, "Deploying a fleet")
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

  # ---- the fleet (docker compose --profile fleet up) -----------------------------------------
  postgres:
    profiles: [fleet]
    image: postgres:16
    environment:
      POSTGRES_USER: multigrasp
      POSTGRES_PASSWORD: ${MULTIGRASP_PG_PASSWORD:-multigrasp}
      POSTGRES_DB: multigrasp
    volumes:
      - fleet-outcomes:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "multigrasp", "-d", "multigrasp"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped

  multigrasp-replica:
    profiles: [fleet]
    image: multigrasp:0.1.0
    build: .
    environment:
      MULTIGRASP_WORKERS: "1"
      MULTIGRASP_LOG_JSON: "true"
      # one store for every replica: a report reaches whichever replica the balancer picks
      MULTIGRASP_OUTCOMES_URL: postgresql://multigrasp:${MULTIGRASP_PG_PASSWORD:-multigrasp}@postgres:5432/multigrasp
    deploy:
      replicas: ${MULTIGRASP_REPLICAS:-3}
    depends_on:
      postgres:
        condition: service_healthy
    restart: unless-stopped

  balancer:
    profiles: [fleet]
    image: haproxy:2.8
    volumes:
      - ./deploy/haproxy/haproxy.cfg:/usr/local/etc/haproxy/haproxy.cfg:ro
    ports:
      - "127.0.0.1:8080:8080"
      - "127.0.0.1:8404:8404"
    depends_on:
      - multigrasp-replica
    restart: unless-stopped

volumes:
  fleet-outcomes:
