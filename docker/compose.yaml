# PostgreSQL and two dambreak servers sharing its queue and store (README: "Running on several
# machines"). Each server stands for a machine; put them on several hosts by pointing each at the
# same DAMBREAK_DATABASE_URL.
#   DAMBREAK_TOKEN=$(head -c 32 /dev/urandom | base64) docker compose -f docker/compose.yaml up --build
#   curl -H "Authorization: Bearer $DAMBREAK_TOKEN" localhost:8081/jobs   # or :8082, the other server
services:
  db:
    image: postgres:15-bookworm
    environment:
      POSTGRES_USER: dambreak
      POSTGRES_PASSWORD: ${DAMBREAK_DB_PASSWORD:-dambreak}
      POSTGRES_DB: dambreak
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "dambreak", "-d", "dambreak"]
      interval: 2s
      retries: 30

  server-a: &server
    build:
      context: ..
      dockerfile: docker/Dockerfile
    environment:
      DAMBREAK_DATABASE_URL: postgresql://dambreak:${DAMBREAK_DB_PASSWORD:-dambreak}@db:5432/dambreak
      DAMBREAK_TOKEN: ${DAMBREAK_TOKEN:?set DAMBREAK_TOKEN, at least 16 characters}
    command: ["--server-name", "server-a"]
    depends_on:
      db:
        condition: service_healthy
    ports:
      - "8081:8080"
    restart: unless-stopped

  server-b:
    <<: *server
    command: ["--server-name", "server-b"]
    ports:
      - "8082:8080"

volumes:
  pgdata:
