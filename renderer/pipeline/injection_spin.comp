#version 460
// GLINT_INJECT_WORK's busy work: one invocation runs `iterations` dependent xorshift steps,
// which no compiler can shorten, and stores the result so the loop is not removed.
layout(local_size_x = 1) in;
layout(binding = 0, std430) buffer Sink { uint value; } sink;
layout(push_constant) uniform Parameters { uint iterations; } parameters;

void main() {
    uint x = 2463534242u + sink.value;
    for (uint i = 0u; i < parameters.iterations; ++i) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
    }
    sink.value = x;
}
