# tat-sumo in a container: the release binary, SUMO 1.28 from PyPI, the towns, routes and
# the shipped models (TAT-CT, the default agent, and the GRU baseline).
# The steps are the README's set-up (scripts/setup.sh) and build, so an image built here
# runs what a checkout runs. Build from the repository root:
#   docker build -f docker/Dockerfile -t tat-sumo .
#   docker run --rm tat-sumo net info --net town05
FROM rust:1-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock ./
COPY src src
COPY tests tests
COPY benches benches
RUN cargo build --release --locked

FROM python:3.11-slim-bookworm
WORKDIR /opt/tat-sumo
COPY scripts scripts
# Same set-up as a checkout: SUMO (eclipse-sumo==1.28.0) and traci/sumolib/libsumo into .venv.
RUN scripts/setup.sh
COPY sumo-nets sumo-nets
COPY routes routes
COPY models models
COPY benches benches
COPY Cargo.toml Cargo.toml
COPY --from=build /src/target/release/tat-sumo /usr/local/bin/tat-sumo
ENV TAT_SUMO_ROOT=/opt/tat-sumo
ENTRYPOINT ["tat-sumo"]
