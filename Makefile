# The two commands a newcomer needs: `make sim NET=networks/junction.net.xml` and `make test`.
# The virtual environment is created and filled on first use.

PYTHON  ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed-stamp

NET     ?= networks/junction.net.xml
ROUTES  ?= $(wildcard routes/$(notdir $(NET:.net.xml=.rou.xml)))
PLANNER ?= momadv2
SECONDS ?= 60
SEED    ?= 0
OUT     ?=
MCAP    ?=
SUITE   ?= suites/default.toml
WORKERS ?=
BACKEND ?= local
BUDGET  ?=
ROUND   ?= 1
INIT    ?= planner/checkpoints/momadv2.pt

.PHONY: help venv sim test networks bench replay score data train dagger clean

help:
	@echo "make sim NET=networks/junction.net.xml [ROUTES=...] [PLANNER=momadv2[:opts]|pdm|idm|cv|expert] [SECONDS=60] [SEED=0] [OUT=dir]"
	@echo "make test       run the test suite"
	@echo "make networks   rebuild networks/*.net.xml from their plain-XML sources with netconvert"
	@echo "make bench      where the time goes: per-stage costs, real-time factors, scoring, memory, scaling"
	@echo "make data       generate MomADv2 expert demonstrations in SUMO (data/, not committed)"
	@echo "make train [BUDGET=minutes]   train MomADv2 stage I + II into planner/checkpoints/momadv2.pt; resumes"
	@echo "                where the last call stopped (BUDGET: stop this call after that many minutes; CL_SUITE=suites/dev.toml:"
	@echo "                keep the checkpoints that drive best on that suite instead of the lowest validation L2)"
	@echo "make dagger ROUND=R [INIT=planner file] [BUDGET=minutes]   closed-loop data round R (MomADv2 with INIT's"
	@echo "                weights drives, PDM-Closed labels; data/dagger/rR/) and a fine-tune of INIT on data/train + every round"
	@echo "                into runs/dagger/rR/momadv2.pt (score it with momadv2:ckpt=...; resumes)"
	@echo "make replay MCAP=runs/<run>/rollout.mcap   re-score a recording, write its .rrd and .png"
	@echo "make score SUITE=suites/default.toml [WORKERS=N] [BACKEND=local|ray] [OUT=dir]   batch scoring"

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q torch==2.13.0
	$(BIN)/python -m pip install -q -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

sim: $(STAMP)
	$(BIN)/cosim sim --net $(NET) $(if $(ROUTES),--routes $(ROUTES)) --planner $(PLANNER) \
		--seconds $(SECONDS) --seed $(SEED) $(if $(OUT),--out $(OUT))

test: $(STAMP)
	$(BIN)/python -m pytest

networks: $(STAMP)
	$(BIN)/python networks/build.py

replay: $(STAMP)
	@test -n "$(MCAP)" || { echo "usage: make replay MCAP=runs/<run>/rollout.mcap"; exit 2; }
	$(BIN)/cosim replay $(MCAP) --rescore --rrd $(MCAP:.mcap=.rrd) --png $(MCAP:.mcap=.png)

data: $(STAMP)
	$(BIN)/python -m planner.data --out data --workers 2

# OMP_WAIT_POLICY=PASSIVE: without it training slows 5-10x whenever another process takes a core
dagger: $(STAMP)
	$(BIN)/python -m planner.dagger --data data --round $(ROUND) --planner momadv2:ckpt=$(INIT) $(if $(WORKERS),--workers $(WORKERS))
	OMP_WAIT_POLICY=PASSIVE $(BIN)/python -m planner.train --data data --out runs/dagger/r$(ROUND) \
		--init $(INIT) --steps1 1500 --steps2 800 --variant-steps 150 --eval-every 300 \
		$(if $(BUDGET),--budget-minutes $(BUDGET))

train: $(STAMP)
	OMP_WAIT_POLICY=PASSIVE $(BIN)/python -m planner.train --data data --out planner/checkpoints \
		--steps1 4800 --steps2 2000 --variant-steps 300 --eval-every 400 --max-minutes 44 \
		$(if $(BUDGET),--budget-minutes $(BUDGET)) $(if $(CL_SUITE),--cl-suite $(CL_SUITE))

score: $(STAMP)
	$(BIN)/cosim batch --suite $(SUITE) --resume --backend $(BACKEND) $(if $(WORKERS),--workers $(WORKERS)) \
		--out $(or $(OUT),runs/score-$(notdir $(SUITE:.toml=)))

bench: $(STAMP)
	$(BIN)/python -m cosim.bench --out runs/bench/bench.json

clean:
	rm -rf runs .pytest_cache
