# tests/unit/engine: engine model unit tests and benchmark
$(eval $(call unit_test,test_engine,tests/unit/engine/test_engine.c tests/unit/engine/engine_fixture.c tests/unit/alloc_counter.c,model_engine,$(MODEL_ENGINE_LDLIBS)))
$(call objs,tests/unit/engine/test_engine.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS) -Itests/unit
$(eval $(call program,bench_engine,tests/unit/engine/bench_engine.c,model_engine,$(MODEL_ENGINE_LDLIBS)))
$(call objs,tests/unit/engine/bench_engine.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS)
BENCHES += tests/unit/engine/bench_engine.sh
$(eval $(call unit_test,test_engine_trans,tests/unit/engine/test_engine_trans.c tests/unit/engine/engine_fixture.c tests/unit/alloc_counter.c,model_engine,$(MODEL_ENGINE_LDLIBS)))
$(call objs,tests/unit/engine/test_engine_trans.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS) -Itests/unit
$(eval $(call program,bench_engine_trans,tests/unit/engine/bench_engine_trans.c,model_engine,$(MODEL_ENGINE_LDLIBS)))
$(call objs,tests/unit/engine/bench_engine_trans.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS) -Isim_host/transient
BENCHES += tests/unit/engine/bench_engine_trans.sh
SCRIPT_TESTS += tests/unit/engine/test_transient_plot.sh
$(eval $(call unit_test,test_engine_subidle,tests/unit/engine/test_engine_subidle.c tests/unit/engine/engine_fixture.c tests/unit/alloc_counter.c,model_engine,$(MODEL_ENGINE_LDLIBS)))
$(call objs,tests/unit/engine/test_engine_subidle.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS) -Isim_host/transient -Itests/unit
$(eval $(call unit_test,test_engine_rt,tests/unit/engine/test_engine_rt.c tests/unit/engine/engine_fixture.c tests/unit/alloc_counter.c,model_engine,$(MODEL_ENGINE_LDLIBS)))
$(call objs,tests/unit/engine/test_engine_rt.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS) -Itests/unit
$(call objs,tests/unit/engine/engine_fixture.c): EXTRA_CFLAGS := $(MODEL_ENGINE_CFLAGS)
