// Type-level checks the strict consumers (consumer.ts, render.ts) share: no declaration the
// package exports is `any`, nor holds one in a parameter, a return value, a property or an
// element, down to a few levels (a silently `any` type checks nothing: a misspelt field, a
// wrong argument all compile). Each Expect<…> fails to compile naming the export that holds one.

/** true for `any` only (0 extends 1 & T holds for no other T) */
export type IsAny<T> = 0 extends 1 & T ? true : false

type Prev = [never, 0, 1, 2, 3, 4, 5]
/** the standard library's own classes: their methods' `thisArg?: any` is not ours */
type Builtin =
  | Float64Array
  | Float32Array
  | Int32Array
  | Uint32Array
  | Uint16Array
  | Uint8Array
  | Int16Array
  | Int8Array
  | Uint8ClampedArray
  | ArrayBuffer
  | Date
  | RegExp
  | Error
  | Promise<unknown>

/** true when T is any, or holds an any within D levels of parameters, returns, properties and elements */
export type HasAny<T, D extends number = 6> =
  IsAny<T> extends true
    ? true
    : [D] extends [never]
      ? false
      : T extends Builtin
        ? false
        : T extends readonly (infer E)[]
          ? HasAny<E, Prev[D]>
          : T extends ReadonlyMap<infer K, infer V>
            ? HasAny<K | V, Prev[D]>
            : T extends ReadonlySet<infer E>
              ? HasAny<E, Prev[D]>
              : T extends (...args: infer A) => infer R
                ? true extends { [K in keyof A]: HasAny<A[K], Prev[D]> }[number]
                  ? true
                  : HasAny<R, Prev[D]>
                : T extends object
                  ? true extends { [K in keyof T]-?: HasAny<T[K], Prev[D]> }[keyof T]
                    ? true
                    : false
                  : false

/** the names of M's members that are or hold an any (never when none does) */
export type AnyMembers<M> = { [K in keyof M]-?: HasAny<M[K]> extends true ? K : never }[keyof M]

/** compiles only for never: Expect<AnyMembers<typeof module>> names the first offending export */
export type Expect<T extends never> = T

/** the names of M's members that are themselves any (for modules whose types hold a peer's own) */
export type AnyMembersShallow<M> = { [K in keyof M]-?: IsAny<M[K]> extends true ? K : never }[keyof M]
