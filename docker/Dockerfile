# Build stage: the README's build steps on Debian 12.
FROM debian:12 AS build
RUN apt-get update && apt-get install -y --no-install-recommends \
      build-essential cmake pkg-config libcpp-httplib-dev nlohmann-json3-dev libeigen3-dev libspdlog-dev libgtest-dev libpng-dev libgif-dev libpq-dev \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
# Portable binary: no -march=native in an image that may run on another CPU.
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DDAMBREAK_NATIVE=OFF -DBUILD_TESTING=OFF \
    && cmake --build build -j2

# Runtime stage: the binary and the shared libraries it links.
FROM debian:12-slim
RUN apt-get update && apt-get install -y --no-install-recommends libcpp-httplib0.11 libspdlog1.10 libgomp1 libpng16-16 libgif7 libpq5 \
    && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/dambreak /usr/local/bin/dambreak
WORKDIR /data
EXPOSE 8080
# Listening beyond loopback, the server starts only with a bearer token: give one with
# -e DAMBREAK_TOKEN=... or mount a token file and name it with -e DAMBREAK_TOKEN_FILE=/run/secrets/tokens.
# With -e DAMBREAK_DATABASE_URL=postgresql://... the jobs live in that database, shared with other
# servers (docker/compose.yaml), studies included; /data is then unused.
ENTRYPOINT ["dambreak", "serve", "--host", "0.0.0.0", "--data-dir", "/data"]
