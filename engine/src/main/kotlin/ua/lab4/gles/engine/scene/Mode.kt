package ua.lab4.gles.engine.scene

/** The app's four modes, in menu order (the assignment's myWorkMode values). A closed set: `when` is exhaustive. */
enum class Mode {
    DIFFUSE,
    SPECULAR,
    PYRAMID,
    NINE_CUBES
}
