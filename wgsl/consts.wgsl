// Numbers every module shares (one PI for the whole shader tree).

const PI: f32 = 3.141592653589793;
const INV_TWO_PI: f32 = 0.15915494309189535;
