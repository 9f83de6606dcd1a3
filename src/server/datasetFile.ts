// The training datasets' file layout, written by referenceDataset.ts and directorDataset.ts and read
// by training/cascade_train/bc.py: one JSON header line, then little-endian float32 arrays.
import { writeFileSync } from 'node:fs';

export function writeDatasetFile(path: string, header: object, floats: Float32Array): void {
  const head = Buffer.from(JSON.stringify(header) + '\n', 'utf8');
  writeFileSync(
    path,
    Buffer.concat([head, Buffer.from(floats.buffer, floats.byteOffset, floats.byteLength)]),
  );
}
