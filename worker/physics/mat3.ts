/** 3×3 matrices as row arrays, the layout of JAT's Matrix.A and of OSK's double[3][3]. */
export type Mat3 = [number[], number[], number[]];

export function zeroMat3(): Mat3 {
  return [
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 0],
  ];
}
