// Shadow-map depth for opaque materials: depth only.
void main() {}
