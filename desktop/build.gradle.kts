// desktop: LWJGL backend (headless EGL on Mesa, GLFW window). Maven twin: desktop/pom.xml.
plugins {
    alias(libs.plugins.kotlin.jvm)
    application
}

kotlin {
    jvmToolchain(17)
}

val lwjglNatives = "natives-linux"

dependencies {
    implementation(project(":engine"))
    implementation(libs.lwjgl)
    implementation(libs.lwjgl.egl)
    implementation(libs.lwjgl.opengles)
    implementation(libs.lwjgl.glfw)
    runtimeOnly(variantOf(libs.lwjgl) { classifier(lwjglNatives) })
    runtimeOnly(variantOf(libs.lwjgl.opengles) { classifier(lwjglNatives) })
    runtimeOnly(variantOf(libs.lwjgl.glfw) { classifier(lwjglNatives) })
    implementation(libs.gson)
    testImplementation(platform(libs.junit.bom))
    testImplementation(libs.junit.jupiter)
    testRuntimeOnly(libs.junit.platform.launcher)
}

application {
    mainClass.set("ua.lab4.gles.desktop.PreviewMain")
}

tasks.test {
    useJUnitPlatform()
    environment("LIBGL_ALWAYS_SOFTWARE", "1")
}
