package ua.lab4.gles.engine.scene

/** A new scene of this mode, as the assignment sets it up. */
internal fun Mode.newScene(): Scene = when (this) {
    Mode.DIFFUSE -> QuadScene.diffuse()
    Mode.SPECULAR -> QuadScene.specular()
    Mode.PYRAMID -> PyramidScene()
    Mode.NINE_CUBES -> NineCubesScene()
}
