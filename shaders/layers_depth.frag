// A surface that is wanted for its depth alone (the nearest dentine).
void main() {}
