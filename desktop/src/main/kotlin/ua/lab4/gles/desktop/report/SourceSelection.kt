package ua.lab4.gles.desktop.report

/**
 * The source texts the report lists, in the order the assignment discusses them: shaders, the mesh builder and its
 * normals, the lighting coefficients, the four scenes, touch handling, the menu, the manifest (about 1,100 lines, at
 * most ~20 pages). An [Excerpt] with [Excerpt.declarations] lists only those declarations (with their KDoc), keeping
 * the file's own line numbers.
 */
object SourceSelection {
    /** One file, whole or only the declarations whose first line contains one of [declarations]. */
    data class Excerpt(val path: String, val declarations: List<String> = emptyList())

    /** A group of listings under one subheading; [titleUk]/[titleEn] are its heading's words. */
    data class Group(val titleUk: String, val titleEn: String, val excerpts: List<Excerpt>) {
        fun title(language: ReportLanguage) = if (language == ReportLanguage.EN) titleEn else titleUk
    }

    private const val SHADERS = "engine/src/main/resources/ua/lab4/gles/shaders"
    private const val ENGINE = "engine/src/main/kotlin/ua/lab4/gles/engine"
    private const val APP = "app/src/main/kotlin/ua/lab4/gles/app"

    /** The file the control questions point to for `reflect` and the formula (phong.frag and lit.vert include it). */
    const val LIGHTING_GLSL = "$SHADERS/lighting.glsl"

    /** The file the control questions point to for the normal as a cross product. */
    const val MESH_BUILDER = "$ENGINE/geometry/MeshBuilder.kt"

    val GROUPS = listOf(
        Group(
            "Шейдери",
            "Shaders",
            listOf("lit.vert", "phong.frag", "lighting.glsl", "point.vert", "point.frag").map {
                Excerpt("$SHADERS/$it")
            }
        ),
        Group("Побудова сітки та нормалі граней", "The mesh and the faces' normals", listOf(Excerpt(MESH_BUILDER))),
        Group(
            "Коефіцієнти та модель освітлення",
            "The lighting coefficients and model",
            listOf(Excerpt("$ENGINE/lighting/Lighting.kt"), Excerpt("$ENGINE/lighting/LightingModel.kt"))
        ),
        Group(
            "Сцени чотирьох режимів",
            "The four modes' scenes",
            listOf("Mode.kt", "QuadScene.kt", "PyramidScene.kt", "NineCubesScene.kt").map {
                Excerpt("$ENGINE/scene/$it")
            }
        ),
        Group(
            "Обробка дотиків (ACTION_DOWN, ACTION_MOVE) і політ камери",
            "Touch handling (ACTION_DOWN, ACTION_MOVE) and the flight",
            listOf(
                Excerpt("$APP/gl/LabSurfaceView.kt", listOf("override fun onTouchEvent")),
                Excerpt("$APP/gl/TouchFeed.kt", listOf("fun send", "fun cancel")),
                Excerpt("$ENGINE/input/LightDragController.kt"),
                Excerpt("$ENGINE/input/FlightController.kt")
            )
        ),
        Group(
            "Меню вибору режиму",
            "The mode menu",
            listOf(
                Excerpt("app/src/main/res/menu/modes.xml"),
                Excerpt(
                    "$APP/MainActivity.kt",
                    listOf("override fun onCreateOptionsMenu", "override fun onOptionsItemSelected")
                ),
                Excerpt("$APP/screen/ModeUi.kt")
            )
        ),
        Group("Маніфест застосунку", "The app's manifest", listOf(Excerpt("app/src/main/AndroidManifest.xml")))
    )

    /** Every source file of the project for `--full-sources`: Kotlin, shaders, resources, the manifest. */
    fun everyFile(root: java.io.File): List<String> = listOf("app/src/main", "engine/src/main").flatMap { dir ->
        java.io.File(root, dir).walk().filter { it.isFile && it.extension in setOf("kt", "vert", "frag", "xml") }
            .map { it.relativeTo(root).path }.sorted().toList()
    }
}
